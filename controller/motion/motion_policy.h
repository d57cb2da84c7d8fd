#pragma once
// Turns the task's MotionRequest into a joint-velocity command each robot period. The methods differ
// here: the MPC (mpc_policy.h), RMPflow, the baseline as Yang et al. 2021 built it (rmpflow_policy.h),
// or the task-space attractor (reactive_policy.h).
#include <optional>

#include "controller/mpc/mpc_goals.h"
#include "controller/robot/robot_state.h"
#include "controller/motion/motion_request.h"

namespace handover {

// What the arm must keep clear of, updated as perception updates.
struct MotionObstacles {
  std::optional<HandObstacle> hand;
  std::optional<Eigen::Vector3d> camera;  // with the hand: the occlusion capsule
  std::optional<BoxObstacle> table;
};

class MotionPolicy {
 public:
  virtual ~MotionPolicy() = default;
  // Start from the robot's commanded state (also after another policy drove the arm).
  virtual void reset(const RobotState& state) = 0;
  virtual JointVelocities update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) = 0;
  // True after the update that found no configuration reaching any of the pose goals (a policy that checks):
  // the task gives up on them instead of waiting for its stall watch.
  virtual bool goalsUnreachable() const { return false; }
  // A policy that plans in its own thread: control steps whose plan was late, in a row now and in all.
  virtual int lateStepsInARow() const { return 0; }
  virtual int lateSteps() const { return 0; }
};

}  // namespace handover
