#pragma once
// Runs the MPC in the robot's loop: every control step (the plan's first dt) it takes the plan's first
// acceleration for the step; every robot period it integrates that acceleration into a joint-velocity
// command. The plan comes from a StepPlanner (step_planner.h): inline, optimised at the step's start
// from its start state (the simulator), or from the MPC's own thread (a real robot).
#include <memory>
#include <vector>

#include "controller/mpc/step_planner.h"
#include "controller/robot/acceleration_integrator.h"
#include "controller/robot/robot_state.h"

namespace handover {

// kInline: the simulator's deterministic loop. kThreaded: the MPC in its own thread, a step ahead.
// kThreadedLockstep: the same, but the loop waits for a late plan (deterministic, for mock robots).
enum class PlannerThreading { kInline, kThreaded, kThreadedLockstep };

class MpcController {
 public:
  MpcController(Mppi& mppi, const JointLimits& limits, double robot_period,
                PlannerThreading threading = PlannerThreading::kInline);
  ~MpcController();

  // Starts from the robot's state (at rest or moving) with a fresh plan.
  void reset(const RobotState& state);
  JointVelocities update(const MpcGoals& goals);
  int iterations() const { return planner() ? planner_->iterations() : 0; }
  // Threaded: control steps whose plan was not finished at their start (the step brakes instead), in a
  // row now and in all.
  int lateStepsInARow() const { return late_in_a_row_; }
  int lateSteps() const { return late_total_; }
  double stepSeconds() const { return periods_per_step_ * period_; }

  using Proposer = StepPlanner::Proposer;
  // Before the first update.
  void setProposer(Proposer proposer);

 private:
  StepPlanner* planner() const { return planner_.get(); }
  void startStep(const MpcGoals& goals);

  Mppi& mppi_;
  AccelerationIntegrator integrator_;
  PlannerThreading threading_;
  double period_;
  int periods_per_step_;
  int period_in_step_ = 0;
  int late_in_a_row_ = 0, late_total_ = 0;
  int steps_since_reset_ = 0;
  Vec7 target_ = Vec7::Zero();
  Proposer proposer_;
  std::unique_ptr<StepPlanner> planner_;
};

}  // namespace handover
