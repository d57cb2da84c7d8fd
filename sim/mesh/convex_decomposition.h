#pragma once
// An approximate convex decomposition of a closed mesh, our own (no Debian package ships one): the solid is
// voxelized, then split best-first by axis-aligned planes, the piece whose hull adds the most volume
// first; each cut goes through the deepest point of the piece's concavity (the empty voxel inside its
// hull farthest from it) on the axis that crosses the least of the piece; children are separated into
// connected parts. A piece's hull is that of the surface inside its voxels (the
// extreme surface samples per voxel), so pieces follow the surface to sample precision, not to a voxel.
// MuJoCo collides every mesh geom as its convex hull: the hull alone would fill a mug's cavity, a ring's
// hole, the gap under a handle, so the gripper could neither reach in nor close round them.
#include <vector>

#include "sim/mesh/convex_hull.h"
#include "sim/mesh/triangle_mesh.h"

namespace handover {

struct DecompositionConfig {
  // Voxel size: about `voxels` in the bounding box, between min_resolution and max_resolution along its
  // longest side (a long thin tool gets fine voxels across).
  int voxels = 100000;
  int min_resolution = 32, max_resolution = 160;
  int max_pieces = 24;
  int min_gap = 3;  // voxels: a piece whose hull holds no empty voxel this far from it is not split
};

// Pieces (at least one; the hull of the whole mesh if nothing could be split) in the mesh frame.
std::vector<ConvexHull> convexDecomposition(const TriangleMesh& mesh, const DecompositionConfig& config = {});

}  // namespace handover
