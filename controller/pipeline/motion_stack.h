#pragma once
// A method's motion: its policy and, for the MPC methods, the sampler that policy plans with. Made in
// one place so that the pipeline and the contact dataset's approaches drive the arm the same way.
#include <cstdint>
#include <memory>

#include "controller/collision/collision_model.h"
#include "controller/motion/motion_policy.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/pipeline/methods.h"
#include "controller/pipeline/pipeline_config.h"

namespace handover {

class Mppi;

struct MotionStack {
  MotionStack();
  MotionStack(MotionStack&&) noexcept;
  MotionStack& operator=(MotionStack&&) noexcept;
  ~MotionStack();
  std::unique_ptr<Mppi> mppi;            // the MPC's; null for the other motions (declared first: outlives the policy)
  std::unique_ptr<MotionPolicy> policy;
};

// `chain` and `collision` must outlive the stack; `seed` seeds the MPC's sampling.
MotionStack makeMotionStack(const PipelineConfig& config, Motion motion, const KinematicChain& chain,
                            const CollisionModel& collision, const Vec7& q_home, double robot_period, std::uint64_t seed,
                            PlannerThreading threading = PlannerThreading::kInline);

}  // namespace handover
