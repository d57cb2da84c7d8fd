#pragma once
// The MPC methods' motion: pose goals (one grasp's standoff, or the goal set) and joint goals go to the
// MPC with the hand, occlusion and table costs; the blocking Grasp's straight lines and holds go to the
// same line follower every method uses (ReactivePolicy), so methods differ only where the paper's do.
// Pose goals that the arm cannot reach from its configuration become a joint goal for a while
// (branch_guide.h). Each MPC step also evaluates a straight-line proposal toward the goal (line_proposal.h) as one particle.
#include "controller/motion/branch_guide.h"
#include "controller/motion/line_proposal.h"
#include "controller/motion/reactive_policy.h"
#include "controller/mpc/mpc_controller.h"

namespace handover {

class MpcPolicy final : public MotionPolicy {
 public:
  // `mppi`, `chain` and `collision` must outlive the policy.
  MpcPolicy(Mppi& mppi, const KinematicChain& chain, const CollisionModel& collision, const ReactiveConfig& line_config,
            const LineProposalConfig& proposal, const BranchGuideConfig& guide, double line_in_m,
            double occlusion_radius, const Vec7& q_home, double robot_period,
            PlannerThreading threading = PlannerThreading::kInline);
  void reset(const RobotState& state) override;
  JointVelocities update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) override;
  int mpcIterations() const { return mpc_.iterations(); }
  const BranchGuide& guide() const { return guide_; }
  bool goalsUnreachable() const override { return guide_.unreachable(); }
  int lateStepsInARow() const override { return mpc_.lateStepsInARow(); }
  int lateSteps() const override { return mpc_.lateSteps(); }

 private:
  MpcController mpc_;
  ReactivePolicy line_;
  BranchGuide guide_;
  bool mpc_active_ = false;
};

}  // namespace handover
