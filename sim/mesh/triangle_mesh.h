#pragma once
// A closed triangle mesh in metres (an object's surface): faces wound counter-clockwise seen from outside.
// The queries the grasp sampler and the holding checks need: nearest surface point, first ray hit, normals.
// Brute force over the triangles: meshes are capped at kMaxTriangles and queried a few thousand times.
#include <optional>
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct TriangleMesh {
  static constexpr int kMaxTriangles = 200000;

  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;

  const Eigen::Vector3d& corner(int face, int k) const { return vertices[faces[face][k]]; }
  Eigen::Vector3d faceNormal(int face) const;  // unit, outward
  double faceArea(int face) const;
  double area() const;
  Eigen::AlignedBox3d bounds() const;
};

struct RayHit {
  double t = 0;  // along the unit direction
  int face = -1;
};
// The nearest hit with t > t_min of the ray origin + t * direction (direction unit).
std::optional<RayHit> castRay(const TriangleMesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double t_min = 0);
// Unsigned distance from p to the surface.
double surfaceDistance(const TriangleMesh& mesh, const Eigen::Vector3d& p);
// Closest point to p on the triangle a, b, c.
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c);

}  // namespace handover
