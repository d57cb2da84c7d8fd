#include "controller/motion/mpc_policy.h"

#include "controller/motion/line_proposal.h"

namespace handover {

MpcPolicy::MpcPolicy(Mppi& mppi, const KinematicChain& chain, const CollisionModel& collision,
                     const ReactiveConfig& line_config, const LineProposalConfig& proposal,
                     const BranchGuideConfig& guide, double line_in_m, double occlusion_radius, const Vec7& q_home,
                     double robot_period, PlannerThreading threading)
    : mpc_(mppi, chain.limits(), robot_period, threading), line_(chain, line_config, q_home, robot_period),
      guide_(chain, collision, guide, line_in_m, occlusion_radius) {
  mpc_.setProposer(lineProposer(chain, mppi.config().dt, proposal));
  guide_.setWaypoint(q_home);
  // Free-running (a real robot's loop): the guide's IK checks leave the loop thread too.
  if (threading == PlannerThreading::kThreaded) guide_.setAsync();
}

void MpcPolicy::reset(const RobotState& state) {
  mpc_.reset(state);
  line_.reset(state);
  guide_.reset();
  mpc_active_ = false;
}

JointVelocities MpcPolicy::update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) {
  const bool use_mpc = request.kind == MotionRequest::Kind::kPoseGoals || request.kind == MotionRequest::Kind::kJointGoal;
  // Hand over from one to the other at the commanded state, so the command stays continuous.
  if (use_mpc && !mpc_active_) mpc_.reset(state);
  if (!use_mpc && mpc_active_) line_.reset(state);
  mpc_active_ = use_mpc;
  if (!use_mpc) return line_.update(state, request, obstacles);
  MpcGoals goals;
  if (request.kind == MotionRequest::Kind::kPoseGoals) {
    if (const std::optional<Vec7> detour = guide_.update(state.time, state.q, request.tcp_goals, obstacles)) goals.q_goal = *detour;
    else goals.tcp_goals = request.tcp_goals;
  } else {
    guide_.reset();
    goals.q_goal = request.q_goal;
  }
  if (request.avoid_hand) {
    goals.hand = obstacles.hand;
    goals.camera = obstacles.hand ? obstacles.camera : std::nullopt;
  }
  goals.table = obstacles.table;
  goals.held_radius = request.held_radius;
  return mpc_.update(goals);
}

}  // namespace handover
