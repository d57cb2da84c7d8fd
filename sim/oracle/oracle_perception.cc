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
  f.field("forget_after", c.forget_after, 1, 1000);
  section(f, "sampling", c.sampling);
}

OracleGraspSource::OracleGraspSource(HandoverWorld& world, const OracleGraspConfig& config, uint64_t seed)
    : world_(world),
      config_(config),
      grasps_(sampleAntipodalGrasps(world.scenario().object, gripper_, config.sampling)),
      clearance_(config.limits(), gripper_),
      hand_(world.scenario().hand.posed(world.scenario().holdingWay().grip)),
      rng_(seed) {
  misses_.assign(grasps_.size(), -1);
}

std::vector<GraspCandidate> OracleGraspSource::generate(double /*t: the world's state is the present*/) {
  std::normal_distribution<double> n(0, 1);
  Pose T_object = world_.objectPose();
  const Eigen::Vector3d dp(n(rng_), n(rng_), n(rng_)), dr(n(rng_), n(rng_), n(rng_));
  T_object.translation() += config_.position_noise * dp;
  const Eigen::Vector3d rot = config_.rotation_noise * dr;
  if (rot.norm() > 0) T_object.linear() = Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix() * T_object.linear();
  const Pose T_palm_world = world_.human().palmPose().inverse();
  std::vector<GraspCandidate> out;
  for (size_t i = 0; i < grasps_.size(); ++i) {
    const Pose T = T_object * grasps_[i].T_object_tcp;
    int& misses = misses_[i];
    if (clearance_.accepts(T, T_palm_world, hand_, grasps_[i].width)) {
      misses = 0;
    } else if (misses >= 0 && ++misses >= config_.forget_after) {
      misses = -1;
    }
    if (misses >= 0) out.push_back({T, grasps_[i].score, static_cast<int>(i), grasps_[i].width});
  }
  return out;
}

OracleHandTracker::OracleHandTracker(HandoverWorld& world, double noise, uint64_t seed)
    : world_(world), noise_(noise), rng_(seed), rng_joints_(seed ^ 0x9e3779b97f4a7c15ull),
      keypoints_(handKeypoints(world.scenario().hand, world.scenario().holdingWay().grip)) {}

HandObservation OracleHandTracker::observe(double t) {
  std::normal_distribution<double> n(0, noise_);
  HandObservation o;
  o.time = t;
  o.tracked = true;
  const Pose T_palm = world_.human().palmPose();
  o.p_base_hand = T_palm.translation() + Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
  auto noisy = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(T_palm * p + Eigen::Vector3d(n(rng_joints_), n(rng_joints_), n(rng_joints_))); };
  o.p_base_wrist = noisy(keypoints_.wrist);
  o.p_base_elbow = noisy(keypoints_.elbow);
  o.p_base_handtip = noisy(keypoints_.tip);
  o.p_base_thumb = noisy(keypoints_.thumb);
  return o;
}

}  // namespace handover
