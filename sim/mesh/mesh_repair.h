#pragma once
// What makes a triangle mesh usable as the surface of a solid object, and the repairs that are safe to make
// silently. Repairs: vertices at exactly the same position welded (STL stores every corner apart), triangles
// with a repeated corner dropped (they have no area and no edge of their own), an inside-out mesh (all faces
// wound inward) flipped. Everything else is a problem for the user to fix in the file.
#include <string>

#include "sim/mesh/triangle_mesh.h"

namespace handover {

struct MeshRepairs {
  int welded_vertices = 0;
  int dropped_faces = 0;
  bool flipped = false;
};

// Welds and drops in place; returns what was done (flipping is done by solidProblem's caller).
MeshRepairs weldAndDropCollapsed(TriangleMesh& mesh);

// The first reason `mesh` cannot bound a solid, as one sentence, or "" if it can: no triangles,
// non-finite coordinates, a degenerate (zero-area) triangle, an edge on one triangle only (a hole), an edge
// on more than two, two neighbours wound against each other.
std::string solidProblem(const TriangleMesh& mesh);

}  // namespace handover
