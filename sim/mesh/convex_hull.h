#pragma once
// The convex hull of a point set (qhull), as a collision piece: its triangles wound outward, its face
// planes, a bounding sphere, its volume, and the exact signed distance from a point.
#include <optional>
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;   // outward
  std::vector<Eigen::Vector4d> planes;  // per face: unit normal n and offset o, n.p + o <= 0 inside
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // bounding sphere
  double radius = 0;
  double volume = 0;

  // Negative inside (minus the depth under the nearest face), the Euclidean distance outside.
  double signedDistance(const Eigen::Vector3d& p) const;
  // signedDistance(p) < d, mostly without the exact distance: a face plane d or more in front of p proves
  // it is not (the polytope lies behind every face plane).
  bool within(const Eigen::Vector3d& p, double d) const;
  // The smallest t >= 0 at which origin + t * direction is inside, or +infinity if it never is.
  double rayEntry(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
};

// Nothing if the points do not span a solid (fewer than 4, or all on a plane).
std::optional<ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace handover
