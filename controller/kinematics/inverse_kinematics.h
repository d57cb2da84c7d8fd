#pragma once
// Inverse kinematics of the TCP pose by damped least squares, inside the joint limits.
#include "controller/kinematics/kinematic_chain.h"

namespace handover {

struct IkOptions {
  int max_iterations = 200;
  double damping = 1e-2;            // lambda in (J J^T + lambda^2 I)^-1; keeps steps bounded near singularities
  double max_step = 0.2;            // rad per iteration and joint
  double position_tolerance = 1e-4; // m
  double angle_tolerance = 1e-3;    // rad
  double limit_margin = 0.01;       // rad kept from each joint limit
  double rotation_weight = 0.3;     // m per rad: how much the orientation error counts against position
};

struct IkResult {
  Vec7 q = Vec7::Zero();
  bool converged = false;
  double position_error = 0;  // m
  double angle_error = 0;     // rad
  int iterations = 0;
};

// From `q_seed`, the configuration whose TCP pose is T_base_tcp. Deterministic.
IkResult solveIk(const KinematicChain& chain, const Pose& T_base_tcp, const Vec7& q_seed, const IkOptions& options = {});

}  // namespace handover
