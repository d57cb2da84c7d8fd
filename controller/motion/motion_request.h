#pragma once
// What the task asks of the arm each robot period; a motion policy (motion_policy.h) executes it.
#include <vector>

#include "controller/common/types.h"

namespace handover {

// What the arm should do now.
struct MotionRequest {
  enum class Kind { kHold, kJointGoal, kPoseGoals, kLine } kind = Kind::kHold;
  std::vector<Pose> tcp_goals;  // kPoseGoals (one, or the goal set), kLine (the line's end)
  Vec7 q_goal = Vec7::Zero();   // kJointGoal
  bool avoid_hand = true;       // the hand and occlusion costs apply (not while grasping)
  double held_radius = -1;      // m: carrying the object, a ball this size at the TCP keeps off the table
};

}  // namespace handover
