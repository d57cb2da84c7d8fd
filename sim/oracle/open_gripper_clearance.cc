#include "sim/oracle/open_gripper_clearance.h"

#include <algorithm>

namespace handover {

OpenGripperClearance::OpenGripperClearance(const OpenGripperLimits& limits, const GripperGeometry& gripper)
    : limits_(limits), max_width_(gripper.max_width), points_(gripper.surfacePoints(gripper.max_width, 0.015)) {
  for (const Eigen::Vector3d& p : points_) centre_ += p / static_cast<double>(points_.size());
  for (const Eigen::Vector3d& p : points_) radius_ = std::max(radius_, (p - centre_).norm());
  fingers_[0] = gripper.fingerSurfacePoints(1, gripper.max_width, 0.015);
  fingers_[1] = gripper.fingerSurfacePoints(-1, gripper.max_width, 0.015);
}

bool OpenGripperClearance::accepts(const Pose& T, const Pose& T_palm_base, const PosedHand& hand, double width) const {
  const Eigen::Vector3d outward = Eigen::Vector3d(T.translation().x(), T.translation().y(), 0).normalized();
  if (T.linear().col(2).dot(outward) < limits_.min_outward_approach) return false;
  const Pose T_palm_tcp = T_palm_base * T;  // the gripper's points in the palm frame: one transform each
  // The hand primitives that any of the gripper's points may come near.
  const uint64_t near = hand.near(T_palm_tcp * centre_, radius_, limits_.hand_clearance);
  for (const Eigen::Vector3d& p_tcp : points_) {
    const double z = T.linear().row(2).dot(p_tcp) + T.translation().z();
    if (z < limits_.table_clearance || hand.within(T_palm_tcp * p_tcp, limits_.hand_clearance, near)) return false;
  }
  // Closing: each finger moves along y toward the other, inside the open gripper's ball (and above the
  // lower finger's open place, which the table check saw).
  if (width < 0) return true;
  width = std::min(width, max_width_);
  for (double w = max_width_ - kSweepStep;; w -= kSweepStep) {
    w = std::max(w, width);
    const Eigen::Vector3d inward(0, (max_width_ - w) / 2, 0);
    for (const Eigen::Vector3d& p : fingers_[0])
      if (hand.within(T_palm_tcp * Eigen::Vector3d(p - inward), limits_.hand_clearance, near)) return false;
    for (const Eigen::Vector3d& p : fingers_[1])
      if (hand.within(T_palm_tcp * Eigen::Vector3d(p + inward), limits_.hand_clearance, near)) return false;
    if (w <= width) return true;
  }
}

}  // namespace handover
