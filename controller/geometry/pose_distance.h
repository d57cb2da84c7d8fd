#pragma once
// How far apart two poses are, in metres.
#include "controller/common/types.h"

namespace handover {

// Position distance plus `rotation_weight` metres per radian of rotation: d(X_a, X_b) of the paper.
inline double poseDistance(const Pose& a, const Pose& b, double rotation_weight) {
  return (a.translation() - b.translation()).norm() +
         rotation_weight * Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace handover
