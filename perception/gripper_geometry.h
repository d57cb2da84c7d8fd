#pragma once
// The Panda gripper as grasp checks see it: two finger boxes and the hand body, in the TCP frame (z the
// approach, y the closing direction).
#include <vector>

#include "controller/common/types.h"

namespace handover {

// The gripper as the grasp checks see it, in the TCP frame (z approach, y closing).
struct GripperGeometry {
  double max_width = 0.08;        // m between the pads, fully open
  double finger_length = 0.053;   // m, from the fingertip back toward the hand
  double finger_tip = 0.008;      // m the fingertips reach past the TCP
  double finger_thickness = 0.018, finger_breadth = 0.021;
  Eigen::Vector3d hand_half_extents{0.031, 0.102, 0.033};
  double hand_centre_z = -0.072;  // m, the hand body's centre on the TCP's z
  double pad_length = 0.03;       // m of finger pad from the tip
  // How far the pads' middle lies behind the TCP along the approach.
  double padOffset() const { return pad_length / 2 - finger_tip; }
  // Points on the surfaces of both fingers (open to `width`) and of the hand body, about `spacing` apart.
  std::vector<Eigen::Vector3d> surfacePoints(double width, double spacing = 0.01) const;
  // The finger on `side` (+1: +y) alone.
  std::vector<Eigen::Vector3d> fingerSurfacePoints(double side, double width, double spacing = 0.01) const;
  // The boxes of the finger on `side` (+1: +y) with the gripper open to `width`, and of the hand body, in
  // the TCP frame (centre, half extents).
  Eigen::Vector3d fingerCentre(double side, double width) const {
    return {0, side * (width / 2 + finger_thickness / 2), finger_tip - finger_length / 2};
  }
  Eigen::Vector3d fingerHalfExtents() const { return {finger_breadth / 2, finger_thickness / 2, finger_length / 2}; }
  Eigen::Vector3d handCentre() const { return {0, 0, hand_centre_z}; }
};

}  // namespace handover
