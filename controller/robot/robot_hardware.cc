#include "controller/robot/robot_hardware.h"

namespace handover {
namespace {
constexpr double kRestVelocity = 1e-6;  // rad/s: a motion may only finish at rest
}

RobotHardware::RobotHardware(const JointLimits& limits, double period) : limits_(limits), validator_(limits, period) {}

ReturnType RobotHardware::fail(const std::string& reason) {
  last_error_ = reason;
  return ReturnType::kError;
}

ReturnType RobotHardware::configure() {
  if (lifecycle_ != Lifecycle::kUnconfigured) return fail("configure: robot is already configured");
  if (onConfigure() != ReturnType::kOk) return ReturnType::kError;
  lifecycle_ = Lifecycle::kInactive;
  return ReturnType::kOk;
}

ReturnType RobotHardware::activate() {
  if (lifecycle_ != Lifecycle::kInactive) return fail("activate: robot must be configured and inactive");
  RobotState s;
  measure(s);
  validator_.reset(s.q, Vec7::Zero());
  applySetpoint(s.q, Vec7::Zero());
  rejected_ = false;
  lifecycle_ = Lifecycle::kActive;
  return ReturnType::kOk;
}

ReturnType RobotHardware::deactivate() {
  if (lifecycle_ != Lifecycle::kActive) return fail("deactivate: robot is not active");
  hold();
  lifecycle_ = Lifecycle::kInactive;
  return ReturnType::kOk;
}

ReturnType RobotHardware::read(RobotState& state) {
  if (lifecycle_ == Lifecycle::kUnconfigured) return fail("read: robot is not configured");
  measure(state);
  state.q_d = validator_.q_d();
  state.dq_d = validator_.dq_d();
  state.ddq_d = validator_.ddq_d();
  state.command_rejected = rejected_;
  return ReturnType::kOk;
}

void RobotHardware::hold() {
  validator_.reset(validator_.q_d(), Vec7::Zero());
  applySetpoint(validator_.q_d(), Vec7::Zero());
}

ReturnType RobotHardware::refuse(const std::string& reason) {
  if (on_refusal_ == OnRefusal::kHold) hold();
  else applySetpoint(validator_.q_d(), validator_.dq_d());
  rejected_ = true;
  return fail(reason);
}

ReturnType RobotHardware::finishWrite(bool accepted, bool motion_finished, const std::string& reason) {
  if (accepted && motion_finished && validator_.dq_d().cwiseAbs().maxCoeff() > kRestVelocity)
    return refuse("motion_finished set while the command is not at rest");
  if (!accepted) return refuse(reason);
  rejected_ = false;
  applySetpoint(validator_.q_d(), validator_.dq_d());
  return ReturnType::kOk;
}

ReturnType RobotHardware::write(const JointVelocities& command) {
  if (lifecycle_ != Lifecycle::kActive) return fail("write: robot is not active");
  std::string reason;
  const bool ok = validator_.acceptVelocity(command.dq, reason);
  return finishWrite(ok, command.motion_finished, reason);
}

ReturnType RobotHardware::write(const JointPositions& command) {
  if (lifecycle_ != Lifecycle::kActive) return fail("write: robot is not active");
  std::string reason;
  const bool ok = validator_.acceptPosition(command.q, reason);
  return finishWrite(ok, command.motion_finished, reason);
}

}  // namespace handover
