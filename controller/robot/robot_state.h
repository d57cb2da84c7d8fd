#pragma once
// Robot state and commands, named as libfranka names them (franka::RobotState, franka::JointVelocities).
#include "controller/common/types.h"

namespace handover {

struct RobotState {
  Vec7 q = Vec7::Zero();       // measured joint positions
  Vec7 dq = Vec7::Zero();      // measured joint velocities
  Vec7 q_d = Vec7::Zero();     // last accepted commanded position
  Vec7 dq_d = Vec7::Zero();    // last accepted commanded velocity
  Vec7 ddq_d = Vec7::Zero();   // commanded acceleration implied by the last two commands
  Vec7 tau_J = Vec7::Zero();   // measured joint torques (motor torque incl. gravity compensation)
  Pose O_T_EE = Pose::Identity();  // end effector (TCP) in the robot base frame
  // External wrench acting on the robot at the flange, in the base frame: force (N) then torque (Nm) about
  // the flange origin. The hand's own weight is subtracted (tared); its inertial forces are not.
  Vec6 O_F_ext_hat_K = Vec6::Zero();
  // Raw 6-axis force/torque sensor at the flange, in the flange frame: the force the arm exerts on the hand.
  Vec6 F_ft_sensor = Vec6::Zero();
  double time = 0.0;           // s, robot clock
  bool command_rejected = false;  // the last write() was refused; the robot is holding still
};

struct JointVelocities {
  Vec7 dq = Vec7::Zero();
  bool motion_finished = false;  // last command of a motion; must be at rest
};

struct JointPositions {
  Vec7 q = Vec7::Zero();
  bool motion_finished = false;
};

}  // namespace handover
