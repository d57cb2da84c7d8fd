#include "sim/mujoco/sim_robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/mjcf/panda_names.h"

namespace handover {

SimRobot::SimRobot(World& world, const KinematicChain& chain, const SimRobotConfig& config)
    : RobotHardware(chain.limits(), world.timestep()), world_(world), chain_(chain), config_(config) {
  const mjModel* m = world.model();
  const auto servos = panda::servoActuators();
  for (int i = 0; i < kDof; ++i) {
    const int j = world.id(mjOBJ_JOINT, chain.jointNames()[i]);
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    servo_[i] = world.id(mjOBJ_ACTUATOR, servos[i]);
    kp_[i] = -m->actuator_biasprm[servo_[i] * mjNBIAS + 1];
    kv_[i] = m->dof_damping[dof_adr_[i]];  // the servo's kv (panda_hardware.cc; panda.urdf declares no damping)
    tau_min_[i] = m->actuator_forcerange[2 * servo_[i]];
    tau_max_[i] = m->actuator_forcerange[2 * servo_[i] + 1];
  }
  finger_qpos_[0] = m->jnt_qposadr[world.id(mjOBJ_JOINT, panda::kFingerJoint1)];
  finger_qpos_[1] = m->jnt_qposadr[world.id(mjOBJ_JOINT, panda::kFingerJoint2)];
  width_tendon_ = world.id(mjOBJ_TENDON, panda::kWidthTendon);
  gripper_actuator_ = world.id(mjOBJ_ACTUATOR, panda::kGripperActuator);
  tcp_site_ = world.id(mjOBJ_SITE, panda::kTcpSite);
  ft_site_ = world.id(mjOBJ_SITE, panda::kFtSite);
  hand_body_ = world.id(mjOBJ_BODY, panda::kHandBody);
  force_adr_ = m->sensor_adr[world.id(mjOBJ_SENSOR, panda::kForceSensor)];
  torque_adr_ = m->sensor_adr[world.id(mjOBJ_SENSOR, panda::kTorqueSensor)];
  if (!(config.gripper_width_initial >= 0 && config.gripper_width_initial <= config.gripper.max_width))
    throw std::invalid_argument("SimRobot: initial gripper width outside [0, max_width]");

  mjData* d = world.data();
  for (int i = 0; i < kDof; ++i) {
    d->qpos[qpos_adr_[i]] = config.q_initial[i];
    d->qvel[dof_adr_[i]] = 0;
  }
  for (int adr : finger_qpos_) d->qpos[adr] = config.gripper_width_initial / 2;
  width_ref_ = config.gripper_width_initial;
  // Until activated, the brakes hold the initial configuration.
  q_set_ = config.q_initial;
  dq_set_.setZero();
  world.forward();
  world.addControlHook([this] { firmwareStep(); });
}

void SimRobot::applySetpoint(const Vec7& q_d, const Vec7& dq_d) {
  q_set_ = q_d;
  dq_set_ = dq_d;
}

void SimRobot::firmwareStep() {
  mjData* d = world_.data();
  for (int i = 0; i < kDof; ++i) {
    const double q = d->qpos[qpos_adr_[i]], dq = d->qvel[dof_adr_[i]];
    const double tau = kp_[i] * (q_set_[i] - q) + kv_[i] * (dq_set_[i] - dq) + d->qfrc_bias[dof_adr_[i]];
    // The actuator adds -kp q, the joint's damping -kv dq: the sum is the clamped servo torque at the
    // step's start. The damping's answer within the step is not clamped (as with MuJoCo's implicit
    // integrator and a clamped actuator): dropping it at saturation made the wrists chatter at the limit.
    d->ctrl[servo_[i]] = std::clamp(tau, tau_min_[i], tau_max_[i]) + kp_[i] * q + kv_[i] * dq;
  }
  gripperStep();
}

void SimRobot::gripperStep() {
  const mjData* d = world_.data();
  const double dt = world_.timestep();
  const double width = d->ten_length[width_tendon_];
  if (action_ != Action::kIdle) {
    const double step = speed_ * dt;
    width_ref_ += std::clamp(target_width_ - width_ref_, -step, step);
    // Stopped: the width has stayed within a band since the anchor. The instantaneous finger speed is not
    // enough: pads squeezing a round object chatter at a few mm/s without going anywhere.
    const bool stopped = std::abs(width - stall_anchor_) <= config_.stall_band;
    if (stopped) {
      stalled_for_ += dt;
    } else {
      stall_anchor_ = width;
      stalled_for_ = 0.0;
    }
    const bool ref_arrived = width_ref_ == target_width_;
    if (action_ == Action::kMove) {
      if (ref_arrived && std::abs(width - target_width_) < 0.001 && stopped) finishAction(true);
      else if (stalled_for_ >= config_.stall_time && std::abs(width - width_ref_) > 0.002) finishAction(false);
    } else if (stalled_for_ >= config_.stall_time && (ref_arrived || std::abs(width - width_ref_) > 0.002)) {
      // Stopped on an object (or fully closed): libfranka's success rule.
      const bool ok = width >= expected_width_ - eps_inner_ && width <= expected_width_ + eps_outer_;
      grasped_ = ok;
      finishAction(ok);
    }
  } else if (grasped_) {
    grasped_ = width >= expected_width_ - eps_inner_ && width <= expected_width_ + eps_outer_;
  }
  world_.data()->ctrl[gripper_actuator_] = width_ref_;
}

void SimRobot::finishAction(bool success) {
  action_ = Action::kIdle;
  last_success_ = success;
}

void SimRobot::startAction(Action action, double target_width, double speed, double force) {
  // The drive pushes with at most `force`: this World's model is its own, so the cap is set on it.
  mjModel* m = world_.model();
  m->actuator_forcerange[2 * gripper_actuator_] = -force;
  m->actuator_forcerange[2 * gripper_actuator_ + 1] = force;
  action_ = action;
  target_width_ = target_width;
  speed_ = speed;
  stalled_for_ = 0;
  stall_anchor_ = -1;
  grasped_ = false;
  width_ref_ = gripperWidth();
}

bool SimRobot::move(double width, double speed) {
  if (!validMove(config_.gripper, width, speed)) return false;
  startAction(Action::kMove, width, speed, config_.gripper_move_force);
  return true;
}

bool SimRobot::grasp(double width, double speed, double force, double eps_inner, double eps_outer) {
  if (!validGrasp(config_.gripper, width, speed, force, eps_inner, eps_outer)) return false;
  expected_width_ = width;
  eps_inner_ = eps_inner;
  eps_outer_ = eps_outer;
  startAction(Action::kGrasp, 0.0, speed, force);  // close until something stops the fingers
  return true;
}

void SimRobot::stop() {
  if (action_ == Action::kIdle) return;
  width_ref_ = gripperWidth();
  finishAction(false);
}

double SimRobot::gripperWidth() const { return world_.data()->ten_length[width_tendon_]; }

GripperState SimRobot::readOnce() const {
  GripperState s;
  s.width = gripperWidth();
  s.max_width = config_.gripper.max_width;
  s.is_grasped = grasped_;
  s.busy = action_ != Action::kIdle;
  s.last_action_succeeded = last_success_;
  s.time = world_.time();
  return s;
}

Pose SimRobot::tcpPoseTruth() const {
  const mjData* d = world_.data();
  Pose T = Pose::Identity();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tcp_site_);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * tcp_site_);
  return T;
}

void SimRobot::measure(RobotState& s) {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  for (int i = 0; i < kDof; ++i) {
    s.q[i] = d->qpos[qpos_adr_[i]];
    s.dq[i] = d->qvel[dof_adr_[i]];
    // The motor's torque over the last step, its damping included (at the step's end: it is implicit).
    s.tau_J[i] = d->actuator_force[servo_[i]] - kv_[i] * s.dq[i];
  }
  s.O_T_EE = chain_.tipPose(s.q);  // from the robot's own model, as a real driver computes it
  s.time = d->time;

  // MuJoCo's force/torque sensor: the wrench the parent (the arm) exerts on the hand subtree, in the site
  // frame. The external wrench balances it together with the hand's weight (tared).
  using CMap3 = Eigen::Map<const Eigen::Vector3d>;
  const Eigen::Vector3d f_site = CMap3(d->sensordata + force_adr_), t_site = CMap3(d->sensordata + torque_adr_);
  s.F_ft_sensor << f_site, t_site;
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * ft_site_);
  const Eigen::Vector3d p_site = CMap3(d->site_xpos + 3 * ft_site_);
  const Eigen::Vector3d com = CMap3(d->subtree_com + 3 * hand_body_);
  const Eigen::Vector3d weight = m->body_subtreemass[hand_body_] * CMap3(m->opt.gravity);
  s.O_F_ext_hat_K.head<3>() = -(R * f_site) - weight;
  s.O_F_ext_hat_K.tail<3>() = -(R * t_site) - (com - p_site).cross(weight);
}

}  // namespace handover
