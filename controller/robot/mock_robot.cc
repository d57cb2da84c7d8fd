#include "controller/robot/mock_robot.h"

namespace handover {

MockRobot::MockRobot(const KinematicChain& chain, const Vec7& q_initial, double period)
    : RobotHardware(chain.limits(), period), chain_(chain), q_(q_initial), dq_(Vec7::Zero()) {
  gripper_.width = gripper_limits_.max_width;
  gripper_.max_width = gripper_limits_.max_width;
}

void MockRobot::measure(RobotState& s) {
  s.q = q_;
  s.dq = dq_;
  s.tau_J.setZero();
  s.O_T_EE = chain_.tipPose(q_);
  s.O_F_ext_hat_K.setZero();
  s.F_ft_sensor.setZero();
  s.time = time_;
}

void MockRobot::applySetpoint(const Vec7& q_d, const Vec7& dq_d) {
  if (!dryRun()) {
    q_ = q_d;
    dq_ = dq_d;
  }
  // activate() sets the first setpoint at the current time; every later one is one period on.
  if (!first_setpoint_) time_ += period();
  first_setpoint_ = false;
  gripper_.time = time_;
}

bool MockRobot::move(double width, double speed) {
  if (!validMove(gripper_limits_, width, speed)) return false;
  gripper_.width = width;
  gripper_.is_grasped = false;
  gripper_.last_action_succeeded = true;
  return true;
}

bool MockRobot::grasp(double width, double speed, double force, double eps_inner, double eps_outer) {
  if (!validGrasp(gripper_limits_, width, speed, force, eps_inner, eps_outer)) return false;
  gripper_.width = object_width_ >= 0 ? object_width_ : 0.0;
  const bool ok = gripper_.width >= width - eps_inner && gripper_.width <= width + eps_outer;
  gripper_.is_grasped = ok;
  gripper_.last_action_succeeded = ok;
  return true;
}

}  // namespace handover
