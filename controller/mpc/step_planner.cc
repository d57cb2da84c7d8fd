#include "controller/mpc/step_planner.h"

namespace handover {

Vec7 optimiseStep(Mppi& mppi, const StepPlanner::Proposer& proposer, const Vec7& q, const Vec7& dq, const MpcGoals& goals) {
  if (proposer) mppi.propose(proposer(q, dq, goals));
  for (int i = 0; i < mppi.config().iterations_per_step; ++i) mppi.iterate(q, dq, goals);
  const Vec7 target = mppi.firstAction();
  mppi.shift();
  return target;
}

}  // namespace handover
