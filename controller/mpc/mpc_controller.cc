#include "controller/mpc/mpc_controller.h"

#include <cmath>
#include <stdexcept>

namespace handover {

MpcController::MpcController(Mppi& mppi, const JointLimits& limits, double robot_period)
    : mppi_(mppi), integrator_(limits, robot_period),
      periods_per_step_(static_cast<int>(std::lround(mppi.config().dt[0] / robot_period))) {
  if (periods_per_step_ < 1 || std::abs(periods_per_step_ * robot_period - mppi.config().dt[0]) > 1e-9)
    throw std::invalid_argument("MpcController: the plan's first dt must be a whole number of robot periods");
}

void MpcController::reset(const RobotState& s) {
  integrator_.reset(s.q_d, s.dq_d, s.ddq_d);
  mppi_.reset();
  period_in_step_ = 0;
}

JointVelocities MpcController::update(const MpcGoals& goals) {
  if (period_in_step_ == 0) {
    if (proposer_) mppi_.propose(proposer_(integrator_.q(), integrator_.dq(), goals));
    for (int i = 0; i < mppi_.config().iterations_per_step; ++i) {
      mppi_.iterate(integrator_.q(), integrator_.dq(), goals);
      ++iterations_;
    }
    target_ = mppi_.firstAction();
    mppi_.shift();
  }
  period_in_step_ = (period_in_step_ + 1) % periods_per_step_;
  JointVelocities cmd;
  cmd.dq = integrator_.step(target_);
  return cmd;
}

}  // namespace handover
