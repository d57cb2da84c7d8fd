#include "controller/motion/line_proposal.h"

#include <algorithm>

#include "controller/geometry/pose_distance.h"
#include "controller/kinematics/resolved_rate.h"

namespace handover {

namespace {

// Rolls out a controller that wants joint velocity `wanted(q)` (scaled into half the speed limits) and
// reaches for it with bounded acceleration; returns the accelerations, one per step of dt.
template <typename Wanted>
std::vector<Vec7> rollOut(const JointLimits& L, const Vec7& q0, const Vec7& dq0, const std::vector<double>& dt,
                          const LineProposalConfig& c, Wanted wanted) {
  const Vec7 a_max = c.acceleration_fraction * L.ddq_max;
  Vec7 q = q0, dq = dq0;
  std::vector<Vec7> actions;
  actions.reserve(dt.size());
  for (double h : dt) {
    Vec7 dq_wanted = wanted(q);
    double scale = 1;
    for (int j = 0; j < kDof; ++j) scale = std::min(scale, 0.5 * L.dq_max[j] / std::max(std::abs(dq_wanted[j]), 1e-12));
    dq_wanted *= scale;
    // The gain never exceeds 1/h: the plan's late steps are long (up to 0.2 s).
    const Vec7 a = (std::min(c.k_velocity, 1.0 / h) * (dq_wanted - dq)).cwiseMax(-a_max).cwiseMin(a_max);
    actions.push_back(a);
    dq += a * h;
    q += dq * h;
  }
  return actions;
}

}  // namespace

void fields(ConfigFields& f, LineProposalConfig& c) {
  f.field("speed", c.speed, 0.01, 1.7);
  f.field("angular_speed", c.angular_speed, 0.01, 2.5);
  f.field("k_position", c.k_position, 0, 100);
  f.field("k_rotation", c.k_rotation, 0, 100);
  f.field("k_velocity", c.k_velocity, 0.1, 1000);
  f.field("damping", c.damping, 1e-4, 1);
  f.field("acceleration_fraction", c.acceleration_fraction, 0.01, 1);
}

std::vector<Vec7> lineProposal(const KinematicChain& chain, const Vec7& q0, const Vec7& dq0, const Pose& goal,
                               const std::vector<double>& dt, const LineProposalConfig& c) {
  return rollOut(chain.limits(), q0, dq0, dt, c, [&](const Vec7& q) {
    Pose T;
    Mat6x7 J;
    chain.tipPoseJacobian(q, T, J);
    return dampedLeastSquares(J, resolvedRateTwist(T, goal, c.k_position, c.k_rotation, c.speed, c.angular_speed), c.damping);
  });
}

std::vector<Vec7> jointProposal(const JointLimits& L, const Vec7& q0, const Vec7& dq0, const Vec7& q_goal,
                                const std::vector<double>& dt, const LineProposalConfig& c) {
  return rollOut(L, q0, dq0, dt, c, [&](const Vec7& q) { return Vec7(c.k_position * (q_goal - q)); });
}

MpcController::Proposer lineProposer(const KinematicChain& chain, std::vector<double> dt, LineProposalConfig config) {
  return [&chain, dt = std::move(dt), config](const Vec7& q, const Vec7& dq, const MpcGoals& goals) {
    if (!goals.tcp_goals.empty()) {
      const Pose T = chain.tipPose(q);
      const Pose* nearest = &goals.tcp_goals.front();
      for (const Pose& g : goals.tcp_goals)
        if (poseDistance(T, g, 0.2) < poseDistance(T, *nearest, 0.2)) nearest = &g;
      return lineProposal(chain, q, dq, *nearest, dt, config);
    }
    if (goals.q_goal) return jointProposal(chain.limits(), q, dq, *goals.q_goal, dt, config);
    return std::vector<Vec7>{};
  };
}

}  // namespace handover
