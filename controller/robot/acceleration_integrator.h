#pragma once
// Turns the MPC's planned acceleration into joint-velocity commands at the robot's rate that the robot
// interface accepts: the acceleration changes within the jerk limit, and velocity, acceleration and
// position (with room to brake) stay inside the limits scaled by `margin`.
#include "controller/kinematics/joint_limits.h"

namespace handover {

class AccelerationIntegrator {
 public:
  AccelerationIntegrator(const JointLimits& limits, double period, double margin = 0.9);

  // From the robot's last commanded state. `ddq`, the acceleration those commands implied, is where the
  // jerk limit starts from: taking over from another controller mid-motion must not jump it.
  void reset(const Vec7& q, const Vec7& dq, const Vec7& ddq = Vec7::Zero());
  // One period toward `target_acceleration`; returns the next velocity command.
  const Vec7& step(const Vec7& target_acceleration);

  const Vec7& q() const { return q_; }
  const Vec7& dq() const { return dq_; }
  const Vec7& ddq() const { return ddq_; }

 private:
  JointLimits limits_;
  double dt_, margin_;
  Vec7 q_ = Vec7::Zero(), dq_ = Vec7::Zero(), ddq_ = Vec7::Zero();
};

}  // namespace handover
