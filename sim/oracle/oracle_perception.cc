#include "sim/oracle/oracle_perception.h"

#include <algorithm>

#include "sim/scenario/shape_distance.h"

namespace handover {

void fields(ConfigFields& f, OracleGraspConfig& c) {
  f.field("position_noise", c.position_noise, 0, 0.1);
  f.field("rotation_noise", c.rotation_noise, 0, 1);
  f.field("hand_clearance", c.hand_clearance, 0, 0.2);
  f.field("table_clearance", c.table_clearance, 0, 0.2);
  f.field("min_outward_approach", c.min_outward_approach, -1, 1);
  section(f, "sampling", c.sampling);
}

OracleGraspSource::OracleGraspSource(HandoverWorld& world, const OracleGraspConfig& config, uint64_t seed)
    : world_(world),
      config_(config),
      grasps_(sampleAntipodalGrasps(world.scenario().object, gripper_, config.sampling)),
      gripper_points_(gripper_.surfacePoints(gripper_.max_width, 0.015)),
      hand_(world.scenario().hand.posed(world.scenario().holdingWay().grip)),
      rng_(seed) {
  // A ball around the open gripper's points (TCP frame): its centroid, its farthest point.
  for (const Eigen::Vector3d& p : gripper_points_) points_centre_ += p / static_cast<double>(gripper_points_.size());
  for (const Eigen::Vector3d& p : gripper_points_) points_radius_ = std::max(points_radius_, (p - points_centre_).norm());
}

std::vector<GraspCandidate> OracleGraspSource::generate(double /*t: the world's state is the present*/) {
  std::normal_distribution<double> n(0, 1);
  Pose T_object = world_.objectPose();
  const Eigen::Vector3d dp(n(rng_), n(rng_), n(rng_)), dr(n(rng_), n(rng_), n(rng_));
  T_object.translation() += config_.position_noise * dp;
  const Eigen::Vector3d rot = config_.rotation_noise * dr;
  if (rot.norm() > 0) T_object.linear() = Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix() * T_object.linear();
  const Pose T_palm_world = world_.human().palmPose().inverse();
  const double table_top = 0.0;
  std::vector<GraspCandidate> out;
  for (size_t i = 0; i < grasps_.size(); ++i) {
    const Pose T = T_object * grasps_[i].T_object_tcp;
    const Pose T_palm_tcp = T_palm_world * T;  // the gripper's points in the palm frame: one transform each
    const Eigen::Vector3d outward = Eigen::Vector3d(T.translation().x(), T.translation().y(), 0).normalized();
    bool ok = T.linear().col(2).dot(outward) >= config_.min_outward_approach;
    // The hand primitives that any of this grasp's gripper points may come near.
    const uint64_t near = hand_.near(T_palm_tcp * points_centre_, points_radius_, config_.hand_clearance);
    for (const Eigen::Vector3d& p_tcp : gripper_points_) {
      if (!ok) break;
      const double z = T.linear().row(2).dot(p_tcp) + T.translation().z();
      if (z < table_top + config_.table_clearance || hand_.within(T_palm_tcp * p_tcp, config_.hand_clearance, near)) {
        ok = false;
        break;
      }
    }
    if (ok) out.push_back({T, grasps_[i].score, static_cast<int>(i), grasps_[i].width});
  }
  return out;
}

OracleHandTracker::OracleHandTracker(HandoverWorld& world, double noise, uint64_t seed)
    : world_(world), noise_(noise), rng_(seed) {}

HandObservation OracleHandTracker::observe(double t) {
  std::normal_distribution<double> n(0, noise_);
  HandObservation o;
  o.time = t;
  o.tracked = true;
  o.p_base_hand = world_.human().palmPose().translation() + Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
  return o;
}

}  // namespace handover
