#pragma once
#include "controller/common/types.h"

namespace handover {

// Per-joint limits of the arm, as Franka publishes them (position, velocity, acceleration, jerk, torque).
struct JointLimits {
  Vec7 q_min = Vec7::Zero();
  Vec7 q_max = Vec7::Zero();
  Vec7 dq_max = Vec7::Zero();
  Vec7 ddq_max = Vec7::Zero();
  Vec7 dddq_max = Vec7::Zero();
  Vec7 tau_max = Vec7::Zero();
};

}  // namespace handover
