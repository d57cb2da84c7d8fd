#pragma once
// What the arm keeps clear of, as primitives in the robot base frame: the human hand as a sphere, the
// table as a box.
#include "controller/common/types.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {

struct SphereObstacle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct BoxObstacle {  // axis-aligned in the base frame
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// Signed distance from p (base frame) to the box: negative inside.
inline double signedDistance(const BoxObstacle& b, const Eigen::Vector3d& p) {
  return geometry::boxDistance(p.data(), b.centre.data(), b.half_extents.data());
}

}  // namespace handover
