#include "controller/task/line_proposal.h"

#include <algorithm>

#include "controller/task/grasp.h"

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

std::vector<Vec7> lineProposal(const KinematicChain& chain, const Vec7& q0, const Vec7& dq0, const Pose& goal,
                               const std::vector<double>& dt, const LineProposalConfig& c) {
  return rollOut(chain.limits(), q0, dq0, dt, c, [&](const Vec7& q) {
    Pose T;
    Mat6x7 J;
    chain.tipPoseJacobian(q, T, J);
    Eigen::Vector3d v = c.k_position * (goal.translation() - T.translation());
    if (v.norm() > c.speed) v *= c.speed / v.norm();
    const Eigen::AngleAxisd dR(goal.linear() * T.linear().transpose());
    Eigen::Vector3d w = c.k_rotation * dR.angle() * dR.axis();
    if (w.norm() > c.angular_speed) w *= c.angular_speed / w.norm();
    Vec6 twist;
    twist << v, w;
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + c.damping * c.damping * Eigen::Matrix<double, 6, 6>::Identity();
    return Vec7(J.transpose() * A.ldlt().solve(twist));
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
