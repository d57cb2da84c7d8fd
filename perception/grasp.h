#pragma once
// A 6-DoF grasp for the Panda's parallel gripper: the TCP pose at the grasp, in the robot base frame.
// The TCP's z is the approach direction (from the hand toward the object), its y the closing direction.
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct GraspCandidate {
  Pose T_base_grasp = Pose::Identity();
  double score = 0;   // grasp quality in [0, 1]
  int id = -1;        // stable across updates for the same grasp on the object (temporal consistency)
  double width = 0;   // m of object between the pads, where the source knows it
};

// How grasp poses are compared: metres plus this many metres per radian (3 cm per 40 degrees).
constexpr double kGraspRotationWeight = 0.043;

// The pose `distance` back from the grasp along its approach axis (the paper's standoff: 0.15 m).
inline Pose standoffPose(const Pose& T_base_grasp, double distance) {
  Pose T = T_base_grasp;
  T.translation() -= distance * T_base_grasp.linear().col(2);
  return T;
}

// The same parallel-jaw grasp turned 180 degrees about its approach axis.
inline Pose flippedGrasp(const Pose& T_base_grasp) {
  Pose T = T_base_grasp;
  T.linear().col(0) = -T_base_grasp.linear().col(0);
  T.linear().col(1) = -T_base_grasp.linear().col(1);
  return T;
}

}  // namespace handover
