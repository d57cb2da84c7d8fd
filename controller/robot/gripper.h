#pragma once
// Parallel gripper, with libfranka's franka::Gripper calls and success rules.
//
// One difference: move() and grasp() start the action and return at once (false for invalid arguments),
// because a simulated robot advances only when its loop steps it. readOnce() reports `busy` while the
// action runs and `last_action_succeeded` when it ends. grasp() succeeds, as in libfranka, when the fingers
// stop with the width inside [width - epsilon_inner, width + epsilon_outer]; is_grasped then stays true
// while the width remains inside those bounds.

namespace handover {

struct GripperState {
  double width = 0.0;      // m, distance between the finger pads
  double max_width = 0.08;
  bool is_grasped = false;
  bool busy = false;       // an action is running
  bool last_action_succeeded = false;
  double time = 0.0;       // s
};

struct GripperLimits {
  double max_width = 0.08;   // m
  double max_speed = 0.2;    // m/s
  double max_force = 100.0;  // N, continuous grasp force
};

class Gripper {
 public:
  virtual ~Gripper() = default;
  virtual bool move(double width, double speed) = 0;
  virtual bool grasp(double width, double speed, double force, double epsilon_inner = 0.005,
                     double epsilon_outer = 0.005) = 0;
  virtual void stop() = 0;
  virtual GripperState readOnce() const = 0;
};

// Argument checks shared by every gripper backend.
inline bool validMove(const GripperLimits& l, double width, double speed) {
  return width >= 0 && width <= l.max_width && speed > 0 && speed <= l.max_speed;
}
inline bool validGrasp(const GripperLimits& l, double width, double speed, double force, double eps_inner,
                       double eps_outer) {
  return validMove(l, width, speed) && force > 0 && force <= l.max_force && eps_inner >= 0 && eps_outer >= 0;
}

}  // namespace handover
