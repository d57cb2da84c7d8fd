#include "sim/mujoco/scripted_human.h"

#include <cmath>
#include <cstring>

#include "sim/mjcf/human_names.h"
#include "sim/mujoco/mj_pose.h"
#include "sim/mjcf/panda_names.h"

namespace handover {
namespace {

void setPose(mjtNum* pos, mjtNum* quat, const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  for (int i = 0; i < 3; ++i) pos[i] = T.translation()[i];
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
}

}  // namespace

ScriptedHuman::ScriptedHuman(World& world, const Scenario& scenario, const HandoverMonitor& monitor)
    : T_palm_object_(scenario.holdingWay().T_object_palm().inverse()),
      world_(world),
      scenario_(scenario),
      monitor_(monitor),
      motion_(scenario) {
  const mjModel* m = world.model();
  mocap_ = m->body_mocapid[world.id(mjOBJ_BODY, human::kHandBody)];
  weld_ = world.id(mjOBJ_EQUALITY, human::kGripWeld);
  const int joint = world.id(mjOBJ_JOINT, human::kObjectJoint);
  object_qpos_ = m->jnt_qposadr[joint];
  object_dof_ = m->jnt_dofadr[joint];
  tcp_site_ = world.id(mjOBJ_SITE, panda::kTcpSite);
  for (int j = 0; j < m->njnt; ++j) {
    const char* body = mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[j]);
    if (m->jnt_type[j] == mjJNT_HINGE && body && std::strncmp(body, "panda_", 6) == 0) robot_dofs_.push_back(m->jnt_dofadr[j]);
  }
  world.addControlHook([this] { control(); });
}

bool ScriptedHuman::holding() const { return world_.model()->eq_active[weld_] != 0; }

void ScriptedHuman::letGo() {
  if (!holding()) return;
  world_.model()->eq_active[weld_] = 0;
  release_time_ = world_.time();
  const mjtNum* tcp = world_.data()->site_xpos + 3 * tcp_site_;
  motion_.startRetreat(release_time_, palmPose().translation() - Eigen::Vector3d(tcp[0], tcp[1], tcp[2]));
}

Pose ScriptedHuman::palmPose() const {
  const mjData* d = world_.data();
  return poseFromMj(d->mocap_pos + 3 * mocap_, d->mocap_quat + 4 * mocap_);
}

Pose ScriptedHuman::heldObjectPose() const { return palmPose() * T_palm_object_; }

void ScriptedHuman::placeAt(double t) {
  mjData* d = world_.data();
  setPose(d->mocap_pos + 3 * mocap_, d->mocap_quat + 4 * mocap_, motion_.T_world_palm(t));
  if (holding()) {
    const Pose T = heldObjectPose();
    setPose(d->qpos + object_qpos_, d->qpos + object_qpos_ + 3, T);
    for (int i = 0; i < 6; ++i) d->qvel[object_dof_ + i] = 0;
  }
  world_.forward();
}

void ScriptedHuman::control() {
  mjData* d = world_.data();
  const double t = d->time;
  if (!motion_.rotationStarted()) {
    for (int dof : robot_dofs_)
      if (std::abs(d->qvel[dof]) > scenario_.robot_moving_speed) motion_.startRotation(t);
  }
  if (!motion_.pushStarted() && holding() && monitor_.robotTouchesObject()) {
    const mjtNum* R = d->site_xmat + 9 * tcp_site_;
    motion_.startPush(t, -Eigen::Vector3d(R[2], R[5], R[8]));  // against the gripper's approach axis
  }
  if (holding() && monitor_.bothFingersDuration() >= scenario_.release_contact_s) letGo();
  if (holding() && scenario_.let_go_at_s && t >= *scenario_.let_go_at_s) letGo();
  // Kinematics for the next step reads the mocap pose set now.
  setPose(d->mocap_pos + 3 * mocap_, d->mocap_quat + 4 * mocap_, motion_.T_world_palm(t + world_.timestep()));
}

}  // namespace handover
