#pragma once
// Who optimises the MPC's plan once per control step (dt[0]).
//
// Inline (the simulator's loop): at the step's start, from the state it starts in, before the step's first
// command. Threaded (the real robot's): in its own thread, during the step before, from the state the
// commands will have reached by then; the 1 kHz loop only takes the finished plan (threaded_step_planner.h).
#include <functional>
#include <vector>

#include "controller/mpc/mppi.h"

namespace handover {

enum class PlanStatus {
  kReady,  // `target` holds the plan's first acceleration for the step starting now
  kLate,   // the plan for this step is not finished
  kNone,   // none was asked for this step (the first step after reset)
};

class StepPlanner {
 public:
  // Asked once per control step, before optimising, from the plan's start state: a guess for
  // Mppi::propose (empty: none), e.g. an ancillary controller's sequence toward the goal.
  using Proposer = std::function<std::vector<Vec7>(const Vec7& q, const Vec7& dq, const MpcGoals& goals)>;

  virtual ~StepPlanner() = default;
  // A fresh plan from the next request on.
  virtual void reset() = 0;
  // The acceleration for the control step that starts now from (q, dq).
  virtual PlanStatus plan(const Vec7& q, const Vec7& dq, const MpcGoals& goals, Vec7& target) = 0;
  // The next step will start from (q, dq): a threaded planner starts on it now.
  virtual void prepare(const Vec7& q, const Vec7& dq, const MpcGoals& goals) = 0;
  // True if plan() returns what prepare() asked for (a step later), false if it plans on the spot.
  virtual bool pipelined() const = 0;
  virtual int iterations() const = 0;
};

// One optimisation of a step: the proposal, the configured iterations, the first action, the shift.
Vec7 optimiseStep(Mppi& mppi, const StepPlanner::Proposer& proposer, const Vec7& q, const Vec7& dq, const MpcGoals& goals);

class InlineStepPlanner final : public StepPlanner {
 public:
  InlineStepPlanner(Mppi& mppi, Proposer proposer) : mppi_(mppi), proposer_(std::move(proposer)) {}
  void reset() override { mppi_.reset(); }
  PlanStatus plan(const Vec7& q, const Vec7& dq, const MpcGoals& goals, Vec7& target) override {
    target = optimiseStep(mppi_, proposer_, q, dq, goals);
    iterations_ += mppi_.config().iterations_per_step;
    return PlanStatus::kReady;
  }
  void prepare(const Vec7&, const Vec7&, const MpcGoals&) override {}
  bool pipelined() const override { return false; }
  int iterations() const override { return iterations_; }

 private:
  Mppi& mppi_;
  Proposer proposer_;
  int iterations_ = 0;
};

}  // namespace handover
