#pragma once
// The task-space attractor (methods attractor, attractor-r; the project's first baseline, before RMPflow,
// rmpflow_policy.h) and every method's straight lines and holds. A reactive controller:
//  - task-space attractor to the (first) TCP goal: v = k_p e_p, w = k_r e_R, each capped (max_speed is
//    set to match the MPC's typical TCP speed, so methods compare at equal speed);
//  - repulsion of the TCP and the wrist from the hand (HandObstacle) within `repulsion_distance`, and from the
//    table top below `table_clearance`; with a collision model, every link sphere near the hand is
//    pushed off it too (through its point Jacobian's transpose, as RMPflow's body-collision policies do);
//  - joint velocities by damped least squares, a null-space pull toward home and away from joint limits;
//  - a joint-space attractor for joint goals; a straight line (attractor without repulsion, `line_speed`,
//    joints about to reach a limit locked out of the solve) for kLine; a smooth stop for kHold.
// The desired joint velocity is tracked through a jerk-limited integrator, so commands are always
// accepted by the robot.
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/collision/collision_model.h"
#include "controller/robot/acceleration_integrator.h"
#include "controller/motion/motion_policy.h"

namespace handover {

struct ReactiveConfig {
  double k_position = 2.0;        // 1/s
  double k_rotation = 2.0;        // 1/s
  double max_speed = 0.29;        // m/s, TCP: the MPC's typical peak (median p95 TCP speed, location suite)
  double max_angular_speed = 1.0; // rad/s
  double line_speed = 0.12;       // m/s, kLine
  double repulsion_distance = 0.12;  // m from the hand's surface
  double repulsion_gain = 1.0;    // times max_speed at contact
  double table_clearance = 0.06;  // m, TCP above the table top
  double damping = 0.05;          // DLS lambda
  double k_null = 0.5;            // 1/s toward home in the null space
  double k_joint = 1.5;           // 1/s, joint goals
  double joint_speed_fraction = 0.5;  // of dq_max, joint goals and the overall cap
  double k_velocity = 12.0;       // 1/s: acceleration = k (dq_desired - dq)
  double acceleration_fraction = 0.5;  // of ddq_max
};
void fields(ConfigFields& f, ReactiveConfig& c);

class ReactivePolicy final : public MotionPolicy {
 public:
  // `collision` (may be null: no link repulsion) and `chain` must outlive the policy.
  ReactivePolicy(const KinematicChain& chain, const ReactiveConfig& config, const Vec7& q_home, double robot_period,
                 const CollisionModel* collision = nullptr);
  void reset(const RobotState& state) override;
  JointVelocities update(const RobotState& state, const MotionRequest& request, const MotionObstacles& obstacles) override;

 private:
  // `line`: joints about to reach a limit are locked out of the solve; otherwise the limits are left to the
  // null-space push and the integrator's braking.
  Vec7 towardPose(const Vec7& q, const Pose& goal, double speed_cap, const MotionObstacles* obstacles,
                  bool line = false) const;
  Vec7 linkRepulsion(const Vec7& q, const HandObstacle& hand) const;

  const KinematicChain& chain_;
  const CollisionModel* collision_;
  ReactiveConfig config_;
  mutable std::vector<Pose> frames_;
  Vec7 q_home_;
  AccelerationIntegrator integrator_;
};

}  // namespace handover
