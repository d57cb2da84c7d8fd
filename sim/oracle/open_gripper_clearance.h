#pragma once
// Whether the open gripper can sit at a TCP pose in the handover: not approaching from behind the object,
// every point of its surface above the table top by `table_clearance` and farther than `hand_clearance`
// from the posed hand. The oracle's grasp filter and the feasibility check share it.
#include <vector>

#include "perception/gripper_geometry.h"
#include "sim/scenario/shape_distance.h"

namespace handover {

struct OpenGripperLimits {
  double hand_clearance = 0.015;  // m
  double table_clearance = 0.01;  // m above the table top (z = 0 in the base frame)
  double min_outward_approach = -0.2;
};

class OpenGripperClearance {
 public:
  explicit OpenGripperClearance(const OpenGripperLimits& limits, const GripperGeometry& gripper = {});
  // T_palm_base: the base frame in the palm's (the hand's points are tested in its frame).
  bool accepts(const Pose& T_base_tcp, const Pose& T_palm_base, const PosedHand& hand) const;

 private:
  OpenGripperLimits limits_;
  std::vector<Eigen::Vector3d> points_;  // the open gripper's surface, TCP frame
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();  // a ball around them
  double radius_ = 0;
};

}  // namespace handover
