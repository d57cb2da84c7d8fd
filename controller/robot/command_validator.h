#pragma once
// Checks each joint command against the Panda's limits before it may reach any actuator.
#include <string>

#include "controller/kinematics/joint_limits.h"

namespace handover {

class CommandValidator {
 public:
  CommandValidator(const JointLimits& limits, double period);

  // Start from a state at rest or moving (zero commanded acceleration).
  void reset(const Vec7& q, const Vec7& dq);

  // Validates the next setpoint (position and velocity after one period). On success it becomes the
  // current setpoint; on failure the setpoint is unchanged and `reason` says which limit and joint.
  bool acceptVelocity(const Vec7& dq, std::string& reason);
  bool acceptPosition(const Vec7& q, std::string& reason);

  const Vec7& q_d() const { return q_d_; }
  const Vec7& dq_d() const { return dq_d_; }
  const Vec7& ddq_d() const { return ddq_d_; }
  double period() const { return dt_; }

 private:
  bool accept(const Vec7& q_next, const Vec7& dq_next, std::string& reason);

  JointLimits limits_;
  double dt_;
  Vec7 q_d_ = Vec7::Zero(), dq_d_ = Vec7::Zero(), ddq_d_ = Vec7::Zero();
};

}  // namespace handover
