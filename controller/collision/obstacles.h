#pragma once
// What the arm keeps clear of, as primitives in the robot base frame: the human hand as a sphere, the
// table as a box.
#include "controller/common/types.h"

namespace handover {

struct SphereObstacle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct BoxObstacle {  // axis-aligned in the base frame
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

}  // namespace handover
