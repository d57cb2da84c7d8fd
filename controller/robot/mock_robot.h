#pragma once
// Mock backend: every accepted command is mirrored to the measured state at once, and the TCP pose comes
// from the kinematic chain (a dry run keeps the joints where they are). The clock advances one period per
// command. The gripper reaches its target at once; grasp() closes on `object_width`.
#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/gripper.h"
#include "controller/robot/robot_hardware.h"

namespace handover {

class MockRobot final : public RobotHardware, public Gripper {
 public:
  MockRobot(const KinematicChain& chain, const Vec7& q_initial, double period = 0.001);

  // Width at which a grasp stops (an object between the fingers); negative: nothing, fingers close fully.
  void setObjectWidth(double width) { object_width_ = width; }

  bool move(double width, double speed) override;
  bool grasp(double width, double speed, double force, double epsilon_inner = 0.005,
             double epsilon_outer = 0.005) override;
  void stop() override {}
  GripperState readOnce() const override { return gripper_; }

 protected:
  void measure(RobotState& state) override;
  void applySetpoint(const Vec7& q_d, const Vec7& dq_d) override;

 private:
  const KinematicChain& chain_;
  GripperLimits gripper_limits_;
  Vec7 q_, dq_;
  double time_ = 0.0;
  bool first_setpoint_ = true;
  double object_width_ = -1.0;
  GripperState gripper_;
};

}  // namespace handover
