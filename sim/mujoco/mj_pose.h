#pragma once
// A MuJoCo position and (w, x, y, z) quaternion as a Pose.
#include <mujoco/mujoco.h>

#include "controller/common/types.h"

namespace handover {

inline Pose poseFromMj(const mjtNum* pos, const mjtNum* quat) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  T.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return T;
}

}  // namespace handover
