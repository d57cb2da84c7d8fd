#include "perception/vision/grasp_tracker.h"

#include <algorithm>
#include <numeric>

#include "perception/vision/rigid_icp.h"

namespace handover {

void fields(ConfigFields& f, GraspTrackerConfig& c) {
  f.field("icp_max_distance", c.icp_max_distance, 0.001, 0.2);
  f.field("icp_iterations", c.icp_iterations, 0, 100);
  f.field("same_grasp", c.same_grasp, 0, 0.5);
  f.field("forget_after", c.forget_after, 1, 1000);
  f.field("max_grasps", c.max_grasps, 1, 10000);
}

GraspTracker::GraspTracker(const GraspTrackerConfig& config, const CloudGraspSampler& sampler)
    : config_(config), sampler_(sampler) {}

void GraspTracker::reset() {
  previous_.clear();
  kept_.clear();
  T_base_object_ = Pose::Identity();
}

std::vector<GraspCandidate> GraspTracker::update(const GraspScene& scene, const Eigen::Vector3d& hand_motion) {
  const std::vector<Eigen::Vector3d>& object = scene.object;
  std::vector<GraspCandidate> out;
  if (object.size() < 3) {
    for (Kept& k : kept_) ++k.misses;
    kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return k.misses >= config_.forget_after; }), kept_.end());
    return out;
  }
  // The object's motion since the last cloud.
  if (previous_.empty()) {
    T_base_object_ = Pose::Identity();
    T_base_object_.translation() = std::accumulate(object.begin(), object.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / object.size();
  } else {
    Pose guess = Pose::Identity();
    guess.translation() = hand_motion;
    const IcpResult icp = alignRigid(previous_, object, guess, config_.icp_max_distance, config_.icp_iterations, &scene.normals);
    T_base_object_ = (icp.matched >= 3 ? icp.motion : guess) * T_base_object_;
  }
  previous_ = object;

  // Kept grasps, carried along and re-placed on the new cloud.
  for (Kept& k : kept_) {
    CloudGrasp g{T_base_object_ * k.T_object_grasp, k.score, k.width};
    if (sampler_.refine(scene, g)) {
      k.T_object_grasp = T_base_object_.inverse() * g.T_base_grasp;
      k.score = g.score;
      k.width = g.width;
      k.misses = 0;
    } else {
      ++k.misses;
    }
  }
  kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return k.misses >= config_.forget_after; }), kept_.end());
  // New candidates where no kept grasp is.
  // The first update searches every orientation; later ones a third each, in turn.
  const int parts = kept_.empty() ? 1 : 3;
  for (const CloudGrasp& g : sampler_.sample(scene, updates_++ % parts, parts)) {
    if (static_cast<int>(kept_.size()) >= config_.max_grasps) break;
    const bool known = std::any_of(kept_.begin(), kept_.end(), [&](const Kept& k) {
      return sameGrasp(T_base_object_ * k.T_object_grasp, g.T_base_grasp, config_.same_grasp);
    });
    if (!known) kept_.push_back({next_id_++, T_base_object_.inverse() * g.T_base_grasp, g.score, g.width, 0});
  }
  // Every kept grasp, also one that did not fit this cloud (occluded by the arm, say): carried by the
  // object's motion, it stays selectable until forgotten.
  for (const Kept& k : kept_) out.push_back({T_base_object_ * k.T_object_grasp, k.score, k.id, k.width});
  std::sort(out.begin(), out.end(), [](const GraspCandidate& a, const GraspCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.id < b.id;
  });
  return out;
}

}  // namespace handover
