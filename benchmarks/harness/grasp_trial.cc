#include "benchmarks/harness/grasp_trial.h"

#include <cmath>

#include "sim/mjcf/panda_names.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/handover_world.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

void setMocap(mjData* d, int mocap, const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = T.translation()[i];
  d->mocap_quat[4 * mocap + 0] = q.w();
  d->mocap_quat[4 * mocap + 1] = q.x();
  d->mocap_quat[4 * mocap + 2] = q.y();
  d->mocap_quat[4 * mocap + 3] = q.z();
}

}  // namespace

GraspTrialResult runGraspTrial(const Scenario& scenario, const Pose& T_base_grasp, const GraspTrialConfig& c) {
  SceneConfig scene;
  scene.floating_gripper = true;
  auto handover = HandoverWorld::create(scenario, scene);
  World& world = handover->world();
  mjModel* m = world.model();
  mjData* d = world.data();
  const int hand_body = world.id(mjOBJ_BODY, panda::kHandBody);
  const int mocap = m->body_mocapid[world.id(mjOBJ_BODY, panda::kGripperTarget)];
  const int actuator = world.id(mjOBJ_ACTUATOR, panda::kGripperActuator);
  const int tendon = world.id(mjOBJ_TENDON, panda::kWidthTendon);
  const int tcp_site = world.id(mjOBJ_SITE, panda::kTcpSite);
  // The hand body's pose for a TCP pose: the TCP sits at a fixed offset in the hand.
  world.forward();
  Pose T_hand_tcp = Pose::Identity();
  T_hand_tcp.translation() = Eigen::Vector3d(d->site_xpos + 3 * tcp_site) - Eigen::Vector3d(d->xpos + 3 * hand_body);
  const Eigen::Matrix3d R_hand = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * hand_body);
  T_hand_tcp.translation() = R_hand.transpose() * T_hand_tcp.translation();
  auto place = [&](const Pose& T_tcp) { setMocap(d, mocap, T_tcp * T_hand_tcp.inverse()); };
  // The hand starts where it is asked to (its free joint), not pulled there from the origin.
  const int free_qpos = m->jnt_qposadr[world.id(mjOBJ_JOINT, "gripper_free")];
  auto teleport = [&](const Pose& T_tcp) {
    place(T_tcp);
    const Pose H = T_tcp * T_hand_tcp.inverse();
    const Eigen::Quaterniond q(H.linear());
    for (int i = 0; i < 3; ++i) d->qpos[free_qpos + i] = H.translation()[i];
    d->qpos[free_qpos + 3] = q.w(), d->qpos[free_qpos + 4] = q.x(), d->qpos[free_qpos + 5] = q.y(), d->qpos[free_qpos + 6] = q.z();
    world.forward();
  };

  // Parked at the standoff, open, while the human brings the object to the handover pose.
  const Eigen::Vector3d approach = T_base_grasp.linear().col(2);
  Pose T = T_base_grasp;
  T.translation() -= c.standoff_m * approach;
  teleport(T);
  d->ctrl[actuator] = 0.08;
  const double t0 = handover->human().motion().handoverPoseTime();
  while (world.time() < t0) world.step();
  GraspTrialResult r;
  auto contact = [&] { r.hand_contact = r.hand_contact || !handover->monitor().contacts().empty(); };

  // In along the approach.
  const double in_s = c.standoff_m / c.approach_speed;
  for (double t = 0; t < in_s; t += world.timestep()) {
    T.translation() = T_base_grasp.translation() - c.standoff_m * (1 - t / in_s) * approach;
    place(T);
    world.step();
    contact();
  }
  // Close with the grasp force, then hold while the human lets go.
  m->actuator_forcerange[2 * actuator] = -c.close_force;
  m->actuator_forcerange[2 * actuator + 1] = c.close_force;
  double width = d->ten_length[tendon];
  for (double t = 0; t < c.hold_s + 0.08 / c.close_speed; t += world.timestep()) {
    width = std::max(0.0, width - c.close_speed * world.timestep());
    d->ctrl[actuator] = width;
    world.step();
    contact();
  }
  // Lift (minimum-jerk), then shake: along x and y and about the approach axis.
  const Pose T_grasped = T;
  for (double t = 0; t < c.lift_s; t += world.timestep()) {
    const double s = t / c.lift_s, smooth = s * s * s * (10 - 15 * s + 6 * s * s);
    T.translation() = T_grasped.translation() + Eigen::Vector3d(0, 0, c.lift_m * smooth);
    place(T);
    world.step();
  }
  const Pose T_lifted = T;
  for (double t = 0; t < c.shake_s; t += world.timestep()) {
    const double s = std::sin(2 * kPi * c.shake_hz * t);
    T.translation() = T_lifted.translation() + c.shake_m * s * Eigen::Vector3d(1, 1, 0).normalized();
    T.linear() = Eigen::AngleAxisd(c.shake_deg * kPi / 180 * s, approach).toRotationMatrix() * T_lifted.linear();
    place(T);
    world.step();
  }
  for (int i = 0; i < 200; ++i) world.step();  // come to rest
  const HandoverMonitor& monitor = handover->monitor();
  r.released = monitor.released();
  r.width = d->ten_length[tendon];
  const Eigen::Vector3d tcp(d->site_xpos + 3 * tcp_site);
  const double gap = (handover->objectPose().translation() - tcp).norm();
  r.held = r.released && !monitor.dropped() && gap < 0.05 + scenario.object.boundingRadius() && r.width > 0.004;
  return r;
}

}  // namespace handover
