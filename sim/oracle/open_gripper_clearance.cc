#include "sim/oracle/open_gripper_clearance.h"

#include <algorithm>

namespace handover {

OpenGripperClearance::OpenGripperClearance(const OpenGripperLimits& limits, const GripperGeometry& gripper)
    : limits_(limits), points_(gripper.surfacePoints(gripper.max_width, 0.015)) {
  for (const Eigen::Vector3d& p : points_) centre_ += p / static_cast<double>(points_.size());
  for (const Eigen::Vector3d& p : points_) radius_ = std::max(radius_, (p - centre_).norm());
}

bool OpenGripperClearance::accepts(const Pose& T, const Pose& T_palm_base, const PosedHand& hand) const {
  const Eigen::Vector3d outward = Eigen::Vector3d(T.translation().x(), T.translation().y(), 0).normalized();
  if (T.linear().col(2).dot(outward) < limits_.min_outward_approach) return false;
  const Pose T_palm_tcp = T_palm_base * T;  // the gripper's points in the palm frame: one transform each
  // The hand primitives that any of the gripper's points may come near.
  const uint64_t near = hand.near(T_palm_tcp * centre_, radius_, limits_.hand_clearance);
  for (const Eigen::Vector3d& p_tcp : points_) {
    const double z = T.linear().row(2).dot(p_tcp) + T.translation().z();
    if (z < limits_.table_clearance || hand.within(T_palm_tcp * p_tcp, limits_.hand_clearance, near)) return false;
  }
  return true;
}

}  // namespace handover
