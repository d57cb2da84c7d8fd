#include "controller/motion/rmpflow_policy.h"

#include <algorithm>
#include <cmath>

#include "controller/geometry/pose_distance.h"
#include "controller/collision/obstacles.h"

namespace handover {
namespace {

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Row7 = Eigen::Matrix<double, 1, 7>;

// The root of the tree: sums of J^T M J and J^T M f over the leaves.
struct Root {
  Mat7 A = Mat7::Zero();
  Vec7 b = Vec7::Zero();
  template <int K>
  void add(const Eigen::Matrix<double, K, 7>& J, const Eigen::Matrix<double, K, K>& M, const Eigen::Matrix<double, K, 1>& f) {
    A.noalias() += J.transpose() * M * J;
    b.noalias() += J.transpose() * (M * f);
  }
  void addScalar(const Row7& J, double m, double f) {
    A.noalias() += m * J.transpose() * J;
    b.noalias() += (m * f) * J.transpose();
  }
  Vec7 solve() const { return (A + 1e-6 * Mat7::Identity()).ldlt().solve(b); }
};

// v_max s(e): |.| -> v_max far from the goal, slope k near it (s(e) = e / h(|e|), h(z) = z + log(1 + e^-2cz) / c).
Eigen::Vector3d softVelocity(const Eigen::Vector3d& e, double v_max, double k) {
  const double z = e.norm();
  if (z < 1e-12) return Eigen::Vector3d::Zero();
  const double c = std::log(2.0) * k / v_max;  // so that near the goal v = k e
  const double h = z + std::log1p(std::exp(-2 * c * z)) / c;
  return v_max * e / h;
}

// The barrier leaves' shared form on a signed distance d within radius r: (acceleration, metric).
std::pair<double, double> barrier(double d, double dd, double r, double a, double b) {
  const double s = std::max(d, 0.002) / r;
  const double w = (1 - s) * (1 - s) / s;
  return {a * 2 * w - b * std::min(dd, 0.0), w};  // 2 w: a at s = 1/2
}

}  // namespace

void fields(ConfigFields& f, RmpflowConfig& c) {
  f.field("max_speed", c.max_speed, 0.01, 1.7);
  f.field("max_angular_speed", c.max_angular_speed, 0.01, 2.5);
  f.field("k_position", c.k_position, 0.01, 100);
  f.field("k_damping", c.k_damping, 0.1, 1000);
  f.field("goal_metric_far", c.goal_metric_far, 1e-3, 1e3);
  f.field("goal_metric_near", c.goal_metric_near, 1e-3, 1e3);
  f.field("goal_metric_radius", c.goal_metric_radius, 1e-3, 10);
  f.field("rotation_metric", c.rotation_metric, 1e-4, 1e3);
  f.field("hand_radius", c.hand_radius, 1e-3, 1);
  f.field("table_radius", c.table_radius, 1e-3, 1);
  f.field("repulsion", c.repulsion, 0, 1000);
  f.field("repulsion_damping", c.repulsion_damping, 0, 1000);
  f.field("limit_fraction", c.limit_fraction, 1e-3, 0.5);
  f.field("k_home", c.k_home, 0, 100);
  f.field("k_cspace_damping", c.k_cspace_damping, 0, 100);
  f.field("cspace_metric", c.cspace_metric, 1e-6, 100);
  f.field("k_joint", c.k_joint, 0, 1000);
  f.field("joint_speed_fraction", c.joint_speed_fraction, 0.01, 1);
  f.field("acceleration_fraction", c.acceleration_fraction, 0.01, 1);
}

RmpflowPolicy::RmpflowPolicy(const KinematicChain& chain, const CollisionModel& collision, const RmpflowConfig& config,
                             const ReactiveConfig& line_config, const Vec7& q_home, double robot_period)
    : chain_(chain), collision_(collision), config_(config), q_home_(q_home), integrator_(chain.limits(), robot_period),
      line_(chain, line_config, q_home, robot_period) {
  frames_.reserve(chain.numFrames());
}

void RmpflowPolicy::reset(const RobotState& state) {
  integrator_.reset(state.q_d, state.dq_d, state.ddq_d);
  line_.reset(state);
  rmp_active_ = false;
}

Vec7 RmpflowPolicy::acceleration(const Vec7& q, const Vec7& dq, const Pose* goal, const Vec7* q_goal,
                                 const MotionObstacles& obstacles) const {
  const RmpflowConfig& c = config_;
  const JointLimits& L = chain_.limits();
  Root root;
  if (goal) {
    Pose T;
    Mat6x7 J;
    chain_.tipPoseJacobian(q, T, J);
    const Eigen::Matrix<double, 3, 7> Jv = J.topRows<3>(), Jw = J.bottomRows<3>();
    const Eigen::Vector3d e = goal->translation() - T.translation();
    const Eigen::Vector3d f = c.k_damping * (softVelocity(e, c.max_speed, c.k_position) - Jv * dq);
    const double m = c.goal_metric_far + (c.goal_metric_near - c.goal_metric_far) *
                                             std::exp(-e.squaredNorm() / (2 * c.goal_metric_radius * c.goal_metric_radius));
    root.add<3>(Jv, m * Eigen::Matrix3d::Identity(), f);
    const Eigen::AngleAxisd dR(goal->linear() * T.linear().transpose());
    const Eigen::Vector3d fw = c.k_damping * (softVelocity(dR.angle() * dR.axis(), c.max_angular_speed, c.k_position) - Jw * dq);
    root.add<3>(Jw, m * c.rotation_metric * Eigen::Matrix3d::Identity(), fw);
  }
  if (q_goal) {
    Vec7 v = c.k_joint / (2 * std::sqrt(c.k_joint)) * (*q_goal - q);  // critically damped: v = k/(2 sqrt k) e
    double scale = 1;
    for (int j = 0; j < kDof; ++j) scale = std::min(scale, c.joint_speed_fraction * L.dq_max[j] / std::max(std::abs(v[j]), 1e-12));
    root.A += Mat7::Identity();
    root.b += 2 * std::sqrt(c.k_joint) * (scale * v - dq);
  }
  // Collision leaves: every link sphere against the hand (its nearest part) and the table box.
  chain_.forward(q, frames_);
  for (const CollisionModel::Link& link : collision_.links) {
    const Pose& T_link = frames_[link.frame];
    for (int s = link.first; s < link.first + link.count; ++s) {
      const Eigen::Vector3d p = T_link * Eigen::Vector3d(collision_.spheres[s].head<3>());
      const double radius = collision_.spheres[s][3];
      auto leaf = [&](double d, const Eigen::Vector3d& n, double r_influence) {
        if (d >= r_influence) return;
        // Point Jacobian's rows along n: joint i (about its frame's origin) moves p by axis x (p - origin).
        Row7 Jd = Row7::Zero();
        for (int f = 1; f <= link.frame; ++f) {
          const KinematicChain::Frame& frame = chain_.frame(f);
          if (frame.joint < 0) continue;
          Jd[frame.joint] += n.dot((frames_[f].linear() * frame.axis).cross(p - frames_[f].translation()));
        }
        const auto [f, m] = barrier(d, Jd.dot(dq), r_influence, c.repulsion, c.repulsion_damping);
        root.addScalar(Jd, m, f);
      };
      if (obstacles.hand) {
        const HandDistance h = handDistance(*obstacles.hand, p);  // the nearest of the hand's parts
        if (!h.away.isZero()) leaf(h.distance - radius, h.away, c.hand_radius);
      }
      if (obstacles.table)  // the table's top face: its normal is up
        leaf(signedDistance(*obstacles.table, p) - radius, Eigen::Vector3d::UnitZ(), c.table_radius);
    }
  }
  // Joint limits, each side of each joint.
  for (int j = 0; j < kDof; ++j) {
    const double r = c.limit_fraction * (L.q_max[j] - L.q_min[j]);
    Row7 e = Row7::Zero();
    e[j] = 1;
    if (q[j] - L.q_min[j] < r) {
      const auto [f, m] = barrier(q[j] - L.q_min[j], dq[j], r, c.repulsion / 0.1, c.repulsion_damping);
      root.addScalar(e, m, f);
    }
    if (L.q_max[j] - q[j] < r) {
      const auto [f, m] = barrier(L.q_max[j] - q[j], -dq[j], r, c.repulsion / 0.1, c.repulsion_damping);
      root.addScalar(-e, m, f);
    }
  }
  // C-space default: home and damping.
  root.A += c.cspace_metric * Mat7::Identity();
  root.b += c.cspace_metric * (c.k_home * (q_home_ - q) - c.k_cspace_damping * dq);
  const Vec7 a_max = c.acceleration_fraction * L.ddq_max;
  return root.solve().cwiseMax(-a_max).cwiseMin(a_max);
}

JointVelocities RmpflowPolicy::update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) {
  const bool rmp = request.kind == MotionRequest::Kind::kPoseGoals || request.kind == MotionRequest::Kind::kJointGoal;
  // Hand over from one to the other at the commanded state, so the command stays continuous.
  if (rmp && !rmp_active_) integrator_.reset(state.q_d, state.dq_d, state.ddq_d);
  if (!rmp && rmp_active_) line_.reset(state);
  rmp_active_ = rmp;
  if (!rmp) return line_.update(state, request, obstacles);
  MotionObstacles avoid = obstacles;
  if (!request.avoid_hand) avoid.hand.reset();
  const Vec7& q = integrator_.q();
  const Pose* goal = nullptr;
  if (request.kind == MotionRequest::Kind::kPoseGoals && !request.tcp_goals.empty()) {
    // The nearest goal (e.g. of a grasp's two flips), as the reactive baseline chooses it.
    const Pose T = chain_.tipPose(q);
    goal = &request.tcp_goals.front();
    for (const Pose& g : request.tcp_goals)
      if (poseDistance(T, g, 0.2) < poseDistance(T, *goal, 0.2)) goal = &g;
  }
  const Vec7 a = acceleration(q, integrator_.dq(), goal, request.kind == MotionRequest::Kind::kJointGoal ? &request.q_goal : nullptr, avoid);
  JointVelocities cmd;
  cmd.dq = integrator_.step(a);
  return cmd;
}

}  // namespace handover
