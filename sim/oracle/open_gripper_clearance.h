#pragma once
// Whether the open gripper can sit at a TCP pose in the handover: not approaching from behind the object,
// every point of its surface above the table top by `table_clearance` and farther than `hand_clearance`
// from the posed hand; and, given the object's width between the pads, the fingers as they close on it
// (sampled every kSweepStep of width down to it) too far from the hand as well. The oracle's grasp
// filter and the feasibility check share it.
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
  // `width`: the object's between the pads (negative: the open gripper alone).
  bool accepts(const Pose& T_base_tcp, const Pose& T_palm_base, const PosedHand& hand, double width = -1) const;

 private:
  // Measured (household_towel, mpc-goalset, seed 1 at 1dcc66e): the open gripper 1.5 cm clear of the hand,
  // the lower finger closed 1.8 cm up onto the towel, beside the little finger, and touched it (1.5 N).
  static constexpr double kSweepStep = 0.01;  // m of width between the closing fingers' samples
  OpenGripperLimits limits_;
  double max_width_;
  std::vector<Eigen::Vector3d> points_;  // the open gripper's surface, TCP frame
  std::vector<Eigen::Vector3d> fingers_[2];  // the open fingers' surfaces alone: [0] the +y finger, [1] the -y
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();  // a ball around them
  double radius_ = 0;
};

}  // namespace handover
