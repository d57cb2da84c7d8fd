#include "controller/mpc/mpc_controller.h"

#include <cmath>
#include <stdexcept>

#include "controller/mpc/threaded_step_planner.h"

namespace handover {

MpcController::MpcController(Mppi& mppi, const JointLimits& limits, double robot_period, PlannerThreading threading)
    : mppi_(mppi), integrator_(limits, robot_period), threading_(threading), period_(robot_period),
      periods_per_step_(static_cast<int>(std::lround(mppi.config().dt[0] / robot_period))) {
  if (periods_per_step_ < 1 || std::abs(periods_per_step_ * robot_period - mppi.config().dt[0]) > 1e-9)
    throw std::invalid_argument("MpcController: the plan's first dt must be a whole number of robot periods");
  setProposer(nullptr);
}

MpcController::~MpcController() = default;

void MpcController::setProposer(Proposer proposer) {
  proposer_ = std::move(proposer);
  planner_.reset();  // the threaded one joins its thread first
  if (threading_ == PlannerThreading::kInline) planner_ = std::make_unique<InlineStepPlanner>(mppi_, proposer_);
  else planner_ = std::make_unique<ThreadedStepPlanner>(mppi_, proposer_, threading_ == PlannerThreading::kThreadedLockstep);
}

void MpcController::reset(const RobotState& s) {
  integrator_.reset(s.q_d, s.dq_d, s.ddq_d);
  planner_->reset();
  period_in_step_ = 0;
  late_in_a_row_ = 0;
  steps_since_reset_ = 0;
}

void MpcController::startStep(const MpcGoals& goals) {
  Vec7 target;
  const PlanStatus status = planner_->plan(integrator_.q(), integrator_.dq(), goals, target);
  if (status == PlanStatus::kReady) {
    target_ = target;
    late_in_a_row_ = 0;
  } else if (status == PlanStatus::kLate) {
    // Brake toward rest within the step (the integrator keeps it inside the jerk and acceleration limits).
    target_ = -integrator_.dq() / stepSeconds();
    ++late_in_a_row_;
    ++late_total_;
  } else if (steps_since_reset_ == 0) {
    target_ = integrator_.ddq();  // the first step after reset has no plan yet: carry on as the commands were
  } else {
    target_ = -integrator_.dq() / stepSeconds();  // none since (the request before reset was dropped): brake
    ++late_in_a_row_;
    ++late_total_;
  }
  ++steps_since_reset_;
  if (!planner_->pipelined()) return;
  AccelerationIntegrator ahead = integrator_;  // where this step's commands will have taken the arm
  for (int i = 0; i < periods_per_step_; ++i) ahead.step(target_);
  planner_->prepare(ahead.q(), ahead.dq(), goals);
}

JointVelocities MpcController::update(const MpcGoals& goals) {
  if (period_in_step_ == 0) startStep(goals);
  period_in_step_ = (period_in_step_ + 1) % periods_per_step_;
  JointVelocities cmd;
  cmd.dq = integrator_.step(target_);
  return cmd;
}

}  // namespace handover
