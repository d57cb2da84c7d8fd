#include "controller/motion/reactive_policy.h"

#include <algorithm>

#include "controller/geometry/pose_distance.h"
#include "controller/kinematics/resolved_rate.h"

namespace handover {
namespace {

// A line's joint is locked when, at its velocity, it would be within the margin of a limit this soon.
constexpr double kLimitLookahead_s = 0.1, kLimitMargin = 0.01;  // s, rad

}  // namespace

void fields(ConfigFields& f, ReactiveConfig& c) {
  f.field("k_position", c.k_position, 0, 100);
  f.field("k_rotation", c.k_rotation, 0, 100);
  f.field("max_speed", c.max_speed, 0.01, 1.7);
  f.field("max_angular_speed", c.max_angular_speed, 0.01, 2.5);
  f.field("line_speed", c.line_speed, 0.01, 1.0);
  f.field("repulsion_distance", c.repulsion_distance, 0, 1);
  f.field("repulsion_gain", c.repulsion_gain, 0, 10);
  f.field("table_clearance", c.table_clearance, 0, 0.5);
  f.field("damping", c.damping, 1e-4, 1);
  f.field("k_null", c.k_null, 0, 100);
  f.field("k_joint", c.k_joint, 0, 100);
  f.field("joint_speed_fraction", c.joint_speed_fraction, 0.01, 1);
  f.field("k_velocity", c.k_velocity, 0.1, 1000);
  f.field("acceleration_fraction", c.acceleration_fraction, 0.01, 1);
}

ReactivePolicy::ReactivePolicy(const KinematicChain& chain, const ReactiveConfig& config, const Vec7& q_home,
                               double robot_period, const CollisionModel* collision)
    : chain_(chain), collision_(collision), config_(config), q_home_(q_home), integrator_(chain.limits(), robot_period) {
  frames_.reserve(chain.numFrames());
}

Vec7 ReactivePolicy::linkRepulsion(const Vec7& q, const HandObstacle& hand) const {
  const ReactiveConfig& c = config_;
  chain_.forward(q, frames_);
  Vec7 dq = Vec7::Zero();
  for (const CollisionModel::Link& link : collision_->links) {
    const Pose& T_link = frames_[link.frame];
    for (int s = link.first; s < link.first + link.count; ++s) {
      const Eigen::Vector3d p = T_link * Eigen::Vector3d(collision_->spheres[s].head<3>());
      const HandDistance h = handDistance(hand, p);
      const double d = h.distance - collision_->spheres[s][3];
      if (d >= c.repulsion_distance || h.away.isZero()) continue;
      const Eigen::Vector3d v = c.repulsion_gain * c.max_speed * (1 - std::max(d, 0.0) / c.repulsion_distance) * h.away;
      // Point Jacobian's transpose: joint i (rotating about its frame's origin) moves p by axis x (p - origin).
      for (int f = 1; f <= link.frame; ++f) {
        const KinematicChain::Frame& frame = chain_.frame(f);
        if (frame.joint < 0) continue;
        const Eigen::Vector3d axis = frames_[f].linear() * frame.axis;
        dq[frame.joint] += axis.cross(p - frames_[f].translation()).dot(v);
      }
    }
  }
  return dq;
}

void ReactivePolicy::reset(const RobotState& state) { integrator_.reset(state.q_d, state.dq_d, state.ddq_d); }

Vec7 ReactivePolicy::towardPose(const Vec7& q, const Pose& goal, double speed_cap, const MotionObstacles* obstacles,
                                bool line) const {
  const ReactiveConfig& c = config_;
  Pose T;
  Mat6x7 J;
  chain_.tipPoseJacobian(q, T, J);
  Vec6 twist = resolvedRateTwist(T, goal, c.k_position, c.k_rotation, speed_cap, c.max_angular_speed);
  auto v = twist.head<3>();

  if (obstacles) {
    if (obstacles->hand) {
      // The TCP and the wrist (the hand's origin, 0.1 m behind the TCP) are pushed off the hand.
      const Eigen::Vector3d tcp = T.translation(), wrist = tcp - 0.1 * T.linear().col(2);
      for (const Eigen::Vector3d& p : {tcp, wrist}) {
        const HandDistance h = handDistance(*obstacles->hand, p);
        if (h.distance < c.repulsion_distance && !h.away.isZero())
          v += c.repulsion_gain * c.max_speed * (1 - std::max(h.distance, 0.0) / c.repulsion_distance) * h.away;
      }
    }
    if (obstacles->table) {
      const double top = obstacles->table->centre.z() + obstacles->table->half_extents.z();
      const double gap = T.translation().z() - top;
      if (gap < c.table_clearance) v.z() += c.k_position * (c.table_clearance - gap);
    }
  }

  // Null space: toward home, and away from joint limits (a push growing in the outer 10% of each range).
  const JointLimits& L = chain_.limits();
  Vec7 secondary = c.k_null * (q_home_ - q);
  for (int i = 0; i < kDof; ++i) {
    const double range = L.q_max[i] - L.q_min[i], margin = 0.1 * range;
    if (q[i] > L.q_max[i] - margin) secondary[i] -= 2.0 * (q[i] - (L.q_max[i] - margin)) / margin;
    if (q[i] < L.q_min[i] + margin) secondary[i] += 2.0 * ((L.q_min[i] + margin) - q[i]) / margin;
  }
  // On a line, a joint about to run into its limit is locked and the others solve the twist without it:
  // left to the integrator's braking, the locked joint's share of the motion would go missing and the
  // TCP run off the line (measured: 0.4 m/s sideways on the towel's line once the elbow stopped).
  Mat6x7 Jf = J;
  Vec7 dq;
  for (int pass = 0; pass <= kDof; ++pass) {
    const Vec7 primary = dampedLeastSquares(Jf, twist, c.damping);
    // The projector uses the (barely regularised) exact pseudo-inverse: the damped one would leak the
    // null-space motion into the task and leave a steady-state error. A locked joint's row of it is its
    // own unit row, so zeroing its secondary keeps it still.
    const Eigen::Matrix<double, 6, 6> A0 = Jf * Jf.transpose() + 1e-8 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - Jf.transpose() * A0.ldlt().solve(Jf);
    dq = primary + N * secondary;
    if (!line) break;
    bool locked = false;
    for (int i = 0; i < kDof; ++i) {
      if (Jf.col(i).isZero()) continue;
      const double ahead = q[i] + kLimitLookahead_s * dq[i];
      if ((dq[i] > 0 && ahead > L.q_max[i] - kLimitMargin) || (dq[i] < 0 && ahead < L.q_min[i] + kLimitMargin)) {
        Jf.col(i).setZero();
        secondary[i] = 0;
        locked = true;
      }
    }
    if (!locked) break;
  }
  if (obstacles && obstacles->hand && collision_) dq += linkRepulsion(q, *obstacles->hand);
  return dq;
}

JointVelocities ReactivePolicy::update(const RobotState& /*state: it plans from its own commanded state*/,
                                       const MotionRequest& request,
                                       const MotionObstacles& obstacles) {
  const ReactiveConfig& c = config_;
  const JointLimits& L = chain_.limits();
  const Vec7& q = integrator_.q();
  Vec7 desired;
  switch (request.kind) {
    case MotionRequest::Kind::kHold: desired.setZero(); break;
    case MotionRequest::Kind::kJointGoal: desired = c.k_joint * (request.q_goal - q); break;
    case MotionRequest::Kind::kPoseGoals: {
      if (request.tcp_goals.empty()) {
        desired.setZero();
        break;
      }
      // An attractor to the nearest goal (e.g. of a grasp's two flips).
      const Pose T = chain_.tipPose(q);
      const Pose* goal = &request.tcp_goals.front();
      for (const Pose& g : request.tcp_goals)
        if (poseDistance(T, g, 0.2) < poseDistance(T, *goal, 0.2)) goal = &g;
      desired = towardPose(q, *goal, c.max_speed, request.avoid_hand ? &obstacles : nullptr);
      break;
    }
    case MotionRequest::Kind::kLine:
      desired = request.tcp_goals.empty() ? Vec7::Zero() : towardPose(q, request.tcp_goals.front(), c.line_speed, nullptr, true);
      break;
  }
  // One scale for all joints keeps the direction of motion.
  double scale = 1;
  for (int i = 0; i < kDof; ++i) scale = std::min(scale, c.joint_speed_fraction * L.dq_max[i] / std::max(std::abs(desired[i]), 1e-12));
  desired *= scale;
  Vec7 a = c.k_velocity * (desired - integrator_.dq());
  a = a.cwiseMax(-c.acceleration_fraction * L.ddq_max).cwiseMin(c.acceleration_fraction * L.ddq_max);
  JointVelocities cmd;
  cmd.dq = integrator_.step(a);
  return cmd;
}

}  // namespace handover
