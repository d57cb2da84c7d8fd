#pragma once
// The baseline's motion as Yang et al. 2021 built it: Riemannian Motion Policies combined by RMPflow
// (Ratliff et al. 2018; Cheng et al. 2018). Each leaf policy on a task space x = phi(q) gives a desired
// acceleration f and a metric M; the root resolves qdd = (sum J^T M J)^+ sum J^T M f (the curvature terms
// J' qd are left out). Leaves:
//  - target attractor on the TCP position: f = k_d (v_max s(e) - xd), s the soft normalisation of the
//    error e (|s| -> 1 far away, linear near the goal), metric growing near the goal;
//  - target attractor on the TCP orientation (angular velocity space, the same form, w_max);
//  - collision avoidance for every link sphere against the hand (its nearest part) and the table box: on the signed
//    distance d, f = a (1 - d/r)^2 / (d/r) - b min(dd, 0), metric w(d) = (r - d)^2 / d inside the radius r;
//  - joint-limit avoidance per joint of the same form, in the outer 10% of each range;
//  - a C-space default: toward home with damping, small metric (the redundancy resolution).
// The TCP speed is capped at the baseline's max_speed (the MPC's median p95 TCP speed): speeds matched as
// the paper did ("keeping the robot velocity the same"). Straight lines and holds go to the line follower
// every method uses (ReactivePolicy), joint goals to a joint attractor leaf with the collision leaves.
#include <vector>

#include "controller/collision/collision_model.h"
#include "controller/common/config_fields.h"
#include "controller/motion/reactive_policy.h"
#include "controller/robot/acceleration_integrator.h"

namespace handover {

struct RmpflowConfig {
  double max_speed = 0.29;          // m/s, TCP (as the attractor's: the MPC's median p95)
  double max_angular_speed = 1.0;   // rad/s
  double k_position = 2.0;          // 1/s near the goal (the soft normalisation's slope)
  double k_damping = 10.0;          // 1/s toward the desired task velocity
  double goal_metric_far = 1.0, goal_metric_near = 10.0, goal_metric_radius = 0.1;  // -, -, m
  double rotation_metric = 0.3;     // (m/rad)^2 against position
  double hand_radius = 0.1;         // m of influence beyond the hand
  double table_radius = 0.05;       // m above the table top
  double repulsion = 4.0;           // m/s^2 at half the influence radius: a (1 - 1/2)^2 / (1/2) = a / 2
  double repulsion_damping = 20.0;  // 1/s on approach
  double limit_fraction = 0.1;      // of each joint's range: the joint-limit leaves' radius
  double k_home = 0.5, k_cspace_damping = 2.0, cspace_metric = 0.02;  // 1/s^2, 1/s, -
  double k_joint = 4.0;             // 1/s^2, joint goals (critically damped with 2 sqrt(k))
  double joint_speed_fraction = 0.5;  // of dq_max, joint goals
  double acceleration_fraction = 0.5; // of ddq_max
};
void fields(ConfigFields& f, RmpflowConfig& c);

class RmpflowPolicy final : public MotionPolicy {
 public:
  // `chain` and `collision` must outlive the policy.
  RmpflowPolicy(const KinematicChain& chain, const CollisionModel& collision, const RmpflowConfig& config,
                const ReactiveConfig& line_config, const Vec7& q_home, double robot_period);
  void reset(const RobotState& state) override;
  JointVelocities update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) override;

  // The resolved acceleration at (q, dq) toward `goal` (or the joint goal), for tests and benchmarks.
  Vec7 acceleration(const Vec7& q, const Vec7& dq, const Pose* goal, const Vec7* q_goal, const MotionObstacles& obstacles) const;

 private:
  const KinematicChain& chain_;
  const CollisionModel& collision_;
  RmpflowConfig config_;
  Vec7 q_home_;
  AccelerationIntegrator integrator_;
  ReactivePolicy line_;
  bool rmp_active_ = false;
  mutable std::vector<Pose> frames_;
};

}  // namespace handover
