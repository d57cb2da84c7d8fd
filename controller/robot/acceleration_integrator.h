#pragma once
// Turns the MPC's planned acceleration into joint-velocity commands at the robot's rate that the robot
// interface accepts: the acceleration changes within the jerk limit, and velocity, acceleration and
// position (with room to brake) stay inside the limits scaled by `margin`.
#include "controller/kinematics/joint_limits.h"

namespace handover {

class AccelerationIntegrator {
 public:
  AccelerationIntegrator(const JointLimits& limits, double period, double margin = 0.9);

  void reset(const Vec7& q, const Vec7& dq);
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
