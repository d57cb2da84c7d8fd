#pragma once
// The narrow contract every robot backend implements (simulated, mock, or a real-robot driver),
// in the style of ros2_control's hardware interface: explicit lifecycle, read() then write() each period.
//
// Safety lives here, not in the backends: every command is checked by CommandValidator. A non-finite
// command, or one that would exceed a position, velocity, acceleration or jerk limit, is refused with
// kError and the robot holds still at its last accepted setpoint (or, on a real robot, repeats the last
// accepted command while its controlled stop takes over: setOnRefusal). A controller may resume from rest.
#include <string>

#include "controller/kinematics/joint_limits.h"
#include "controller/robot/command_validator.h"
#include "controller/robot/robot_state.h"

namespace handover {

enum class ReturnType { kOk, kError };
enum class Lifecycle { kUnconfigured, kInactive, kActive };

class RobotHardware {
 public:
  RobotHardware(const JointLimits& limits, double period);
  virtual ~RobotHardware() = default;
  RobotHardware(const RobotHardware&) = delete;
  RobotHardware& operator=(const RobotHardware&) = delete;

  ReturnType configure();   // Unconfigured -> Inactive
  ReturnType activate();    // Inactive -> Active: commands are accepted from here
  ReturnType deactivate();  // Active -> Inactive: the robot holds still

  ReturnType read(RobotState& state);
  ReturnType write(const JointVelocities& command);
  ReturnType write(const JointPositions& command);

  Lifecycle lifecycle() const { return lifecycle_; }
  double period() const { return validator_.period(); }
  const JointLimits& limits() const { return limits_; }
  // Why the last call returned kError.
  const std::string& lastError() const { return last_error_; }
  // Dry run: commands are validated and become the commanded state as usual, but the backend moves
  // nothing (the measured state stays where the robot is).
  void setDryRun(bool dry_run) { dry_run_ = dry_run; }
  bool dryRun() const { return dry_run_; }
  // What a refusal does: kHold stops at the last accepted setpoint at once (the simulator's and mock's
  // servo absorb the step); kKeepLastCommand repeats the last accepted command for the period, so that
  // the caller's controlled stop can brake from it (a real robot, whose velocity must stay continuous).
  enum class OnRefusal { kHold, kKeepLastCommand };
  void setOnRefusal(OnRefusal r) { on_refusal_ = r; }

 protected:
  // Measured part of the state: q, dq, tau_J, O_T_EE, wrenches, time.
  virtual void measure(RobotState& state) = 0;
  // Drive the joints toward this setpoint from now on (called only with validated setpoints; in a dry
  // run too, where the backend must not move).
  virtual void applySetpoint(const Vec7& q_d, const Vec7& dq_d) = 0;
  virtual ReturnType onConfigure() { return ReturnType::kOk; }
  // For a backend's own failures (a driver's exception): kError with the reason as lastError().
  ReturnType backendError(const std::string& reason) { return fail(reason); }

 private:
  ReturnType fail(const std::string& reason);
  ReturnType refuse(const std::string& reason);
  ReturnType finishWrite(bool accepted, bool motion_finished, const std::string& reason);
  void hold();

  JointLimits limits_;
  CommandValidator validator_;
  Lifecycle lifecycle_ = Lifecycle::kUnconfigured;
  bool rejected_ = false;
  bool dry_run_ = false;
  OnRefusal on_refusal_ = OnRefusal::kHold;
  std::string last_error_;
};

}  // namespace handover
