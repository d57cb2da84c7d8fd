#include "controller/pipeline/motion_stack.h"

#include "controller/motion/mpc_policy.h"
#include "controller/motion/reactive_policy.h"
#include "controller/motion/rmpflow_policy.h"
#include "controller/mpc/mppi.h"

namespace handover {

MotionStack::MotionStack() = default;
MotionStack::MotionStack(MotionStack&&) noexcept = default;
MotionStack& MotionStack::operator=(MotionStack&&) noexcept = default;
MotionStack::~MotionStack() = default;

MotionStack makeMotionStack(const PipelineConfig& config, Motion motion, const KinematicChain& chain,
                            const CollisionModel& collision, const Vec7& q_home, double dt, std::uint64_t seed,
                            PlannerThreading threading) {
  MotionStack s;
  if (motion == Motion::mpc) {
    MppiConfig mppi_config = config.mppi;
    mppi_config.seed = seed;
    s.mppi = std::make_unique<Mppi>(chain, collision, mppi_config, config.costs);
    s.policy = std::make_unique<MpcPolicy>(*s.mppi, chain, collision, config.reactive, config.proposal, config.branch_guide,
                                           config.task.standoff_m,
                                           config.costs.occlusion.enabled ? config.costs.occlusion.params.radius : -1.0,
                                           q_home, dt, threading);
  } else if (motion == Motion::rmpflow) {
    s.policy = std::make_unique<RmpflowPolicy>(chain, collision, config.rmpflow, config.reactive, q_home, dt);
  } else {
    s.policy = std::make_unique<ReactivePolicy>(chain, config.reactive, q_home, dt, &collision);
  }
  return s;
}

}  // namespace handover
