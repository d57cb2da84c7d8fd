#pragma once
// Resolved-rate motion: the TCP twist that closes a pose error, and the joint velocities that produce a
// twist by damped least squares. Shared by IK, the baseline's attractor and the MPC's line proposal.
#include "controller/common/types.h"

namespace handover {

// v = k_position (p_goal - p), w = k_rotation * (the rotation from T to goal as angle * axis, base frame),
// each capped in norm. Linear part first.
inline Vec6 resolvedRateTwist(const Pose& T, const Pose& goal, double k_position, double k_rotation, double max_speed,
                              double max_angular_speed) {
  Eigen::Vector3d v = k_position * (goal.translation() - T.translation());
  if (v.norm() > max_speed) v *= max_speed / v.norm();
  const Eigen::AngleAxisd dR(goal.linear() * T.linear().transpose());
  Eigen::Vector3d w = k_rotation * dR.angle() * dR.axis();
  if (w.norm() > max_angular_speed) w *= max_angular_speed / w.norm();
  Vec6 twist;
  twist << v, w;
  return twist;
}

// J^T (J J^T + lambda^2 I)^-1 twist: bounded joint velocities near singularities.
inline Vec7 dampedLeastSquares(const Mat6x7& J, const Vec6& twist, double lambda) {
  const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
  return J.transpose() * A.llt().solve(twist);  // positive definite by the damping
}

}  // namespace handover
