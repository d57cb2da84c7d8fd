#include "sim/sensors/skeleton_tracker.h"

#include <algorithm>
#include <cmath>

#include "sim/scenario/hand_keypoints.h"

namespace handover {

void fields(ConfigFields& f, SkeletonTrackerConfig& c) {
  f.field("bias", c.bias, 0, 0.1);
  f.field("jitter", c.jitter, 0, 0.1);
  f.field("predicted_jitter", c.predicted_jitter, 0, 0.1);
  f.field("occlusion_tolerance", c.occlusion_tolerance, 0.001, 0.5);
  f.field("window", c.window, 0, 20);
}

SkeletonTracker::SkeletonTracker(HandoverWorld& world, const SkeletonTrackerConfig& config, uint64_t seed)
    : world_(world), config_(config), rng_(seed), rng_tips_(seed ^ 0x9e3779b97f4a7c15ull) {
  const Scenario& s = world.scenario();
  const HandKeypoints k = handKeypoints(s.hand, s.holdingWay().grip);
  palm_wrist_ = k.wrist;
  palm_elbow_ = k.elbow;
  palm_tip_ = k.tip;
  palm_thumb_ = k.thumb;
  std::normal_distribution<double> n(0, config.bias);
  for (Eigen::Vector3d* b : {&bias_palm_, &bias_wrist_, &bias_elbow_}) *b = Eigen::Vector3d(n(rng_), n(rng_), n(rng_));
  for (Eigen::Vector3d* b : {&bias_tip_, &bias_thumb_}) *b = Eigen::Vector3d(n(rng_tips_), n(rng_tips_), n(rng_tips_));
}

bool SkeletonTracker::visible(const RgbdFrame& frame, const Eigen::Vector3d& p_base) const {
  const CameraIntrinsics& K = frame.intrinsics;
  const Eigen::Vector3d p = frame.T_base_camera.inverse() * p_base;
  if (p.z() <= 0.01) return false;
  const int u = static_cast<int>(std::lround(K.cx + K.fx * p.x() / p.z()));
  const int v = static_cast<int>(std::lround(K.cy + K.fy * p.y() / p.z()));
  if (u < 0 || v < 0 || u >= K.width || v >= K.height) return false;
  // Visible if any return around the joint's pixel lies no more than the tolerance in front of it.
  for (int dv = -config_.window; dv <= config_.window; ++dv)
    for (int du = -config_.window; du <= config_.window; ++du) {
      const int uu = std::clamp(u + du, 0, K.width - 1), vv = std::clamp(v + dv, 0, K.height - 1);
      const float z = frame.depth[frame.index(uu, vv)];
      if (!(z > 0) || z >= p.z() - config_.occlusion_tolerance) return true;
    }
  return false;
}

HandObservation SkeletonTracker::observe(double t, const RgbdFrame* depth) {
  const Pose T_palm = world_.human().palmPose();
  const Eigen::Vector3d palm = T_palm.translation(), wrist = T_palm * palm_wrist_, elbow = T_palm * palm_elbow_;
  truth_ = palm;
  const bool checked = depth && !depth->depth.empty();
  visibility_.palm = !checked || visible(*depth, palm);
  visibility_.wrist = !checked || visible(*depth, wrist);
  visibility_.tip = !checked || visible(*depth, T_palm * palm_tip_);
  visibility_.thumb = !checked || visible(*depth, T_palm * palm_thumb_);
  std::normal_distribution<double> n(0, 1);
  auto jitter = [&] { return Eigen::Vector3d(n(rng_), n(rng_), n(rng_)); };
  // Every draw is made each frame, so that the stream does not depend on visibility.
  const Eigen::Vector3d j_palm = jitter(), j_wrist = jitter(), j_elbow = jitter();
  const Eigen::Vector3d j_tip(n(rng_tips_), n(rng_tips_), n(rng_tips_)), j_thumb(n(rng_tips_), n(rng_tips_), n(rng_tips_));
  auto report = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& bias, const Eigen::Vector3d& j, bool seen) {
    return Eigen::Vector3d(p + bias + (seen ? config_.jitter : config_.predicted_jitter) * j);
  };
  HandObservation o;
  o.time = t;
  o.tracked = visibility_.any();
  if (!o.tracked) return o;
  o.p_base_hand = report(palm, bias_palm_, j_palm, visibility_.palm);
  o.p_base_wrist = report(wrist, bias_wrist_, j_wrist, visibility_.wrist);
  o.p_base_elbow = report(elbow, bias_elbow_, j_elbow, false);
  o.p_base_handtip = report(T_palm * palm_tip_, bias_tip_, j_tip, visibility_.tip);
  o.p_base_thumb = report(T_palm * palm_thumb_, bias_thumb_, j_thumb, visibility_.thumb);
  return o;
}

}  // namespace handover
