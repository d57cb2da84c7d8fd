#pragma once
// The MuJoCo Panda behind the same interface a real-robot driver implements.
//
// Each physics step (1 kHz) its firmware hook drives the joint servos toward the last accepted setpoint
// with the torque kp (q_d - q) + kv (dq_d - dq) + gravity/Coriolis compensation, clamped to the effort limit
// (as the Panda's own controller compensates them; a payload is not compensated; kv is the joint's damping,
// which the physics integrates implicitly), and runs the gripper: the width reference ramps at the commanded speed
// with the drive force capped at the commanded force. The period is the physics timestep: call
// read(), write() and world.step() once each per period.
#include <array>

#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/gripper.h"
#include "controller/robot/panda_constants.h"
#include "controller/robot/robot_hardware.h"
#include "sim/mujoco/world.h"

namespace handover {

struct SimRobotConfig {
  Vec7 q_initial = pandaHome();
  double gripper_width_initial = 0.08;  // m
  GripperLimits gripper;
  double gripper_move_force = 100.0;   // N, force cap while moving (not grasping)
  double stall_band = 0.0003;          // m: the fingers count as stopped while the width stays this close ...
  double stall_time = 0.05;            // s ... for this long; then an action ends
};

class SimRobot final : public RobotHardware, public Gripper {
 public:
  // `world` and `chain` must outlive the robot. Joint and actuator names come from panda_names.h.
  SimRobot(World& world, const KinematicChain& chain, const SimRobotConfig& config = {});

  bool move(double width, double speed) override;
  bool grasp(double width, double speed, double force, double epsilon_inner = 0.005,
             double epsilon_outer = 0.005) override;
  void stop() override;
  GripperState readOnce() const override;

  // Simulator truth, for tests and metrics (a real driver has no such calls).
  Pose tcpPoseTruth() const;
  double gripperWidth() const;

 protected:
  void measure(RobotState& state) override;
  void applySetpoint(const Vec7& q_d, const Vec7& dq_d) override;

 private:
  enum class Action { kIdle, kMove, kGrasp };
  void firmwareStep();
  void gripperStep();
  void startAction(Action action, double target_width, double speed, double force);
  void finishAction(bool success);

  World& world_;
  const KinematicChain& chain_;
  SimRobotConfig config_;
  std::array<int, kDof> qpos_adr_{}, dof_adr_{}, servo_{};
  Vec7 kp_, kv_, tau_min_, tau_max_;
  int finger_qpos_[2]{}, width_tendon_, gripper_actuator_, tcp_site_, ft_site_, hand_body_;
  int force_adr_, torque_adr_;
  Vec7 q_set_, dq_set_;

  // Gripper firmware state.
  Action action_ = Action::kIdle;
  double width_ref_, target_width_ = 0, speed_ = 0, expected_width_ = 0, eps_inner_ = 0, eps_outer_ = 0;
  double stalled_for_ = 0, stall_anchor_ = -1;
  bool grasped_ = false, last_success_ = false;
};

}  // namespace handover
