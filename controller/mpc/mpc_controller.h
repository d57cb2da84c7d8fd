#pragma once
// Runs the MPC in the robot's loop: every control step (the plan's first dt) it optimises from the
// commanded state and takes the plan's first acceleration; every robot period it integrates that
// acceleration into a joint-velocity command.
#include <functional>
#include <vector>

#include "controller/robot/acceleration_integrator.h"
#include "controller/mpc/mppi.h"
#include "controller/robot/robot_state.h"

namespace handover {

class MpcController {
 public:
  MpcController(Mppi& mppi, const JointLimits& limits, double robot_period);

  // Starts from the robot's state (at rest or moving) with a fresh plan.
  void reset(const RobotState& state);
  JointVelocities update(const MpcGoals& goals);
  int iterations() const { return iterations_; }

  // Asked once per control step, before optimising, from the plan's start state: a guess for
  // Mppi::propose (empty: none), e.g. an ancillary controller's sequence toward the goal.
  using Proposer = std::function<std::vector<Vec7>(const Vec7& q, const Vec7& dq, const MpcGoals& goals)>;
  void setProposer(Proposer proposer) { proposer_ = std::move(proposer); }

 private:
  Mppi& mppi_;
  AccelerationIntegrator integrator_;
  int periods_per_step_;
  int period_in_step_ = 0;
  int iterations_ = 0;
  Vec7 target_ = Vec7::Zero();
  Proposer proposer_;
};

}  // namespace handover
