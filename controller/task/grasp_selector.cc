#include "controller/task/grasp_selector.h"

#include <algorithm>

#include "controller/geometry/pose_distance.h"

namespace handover {

void fields(ConfigFields& f, GraspSelectionConfig& c) {
  f.field("w_score", c.w_score, 0, 1e4);
  f.field("min_score", c.min_score, 0, 1);
  f.field("w_prev", c.w_prev, 0, 1e4);
  f.field("w_home", c.w_home, 0, 1e4);
  f.field("w_reach", c.w_reach, 0, 1e4);
  f.field("reach_scale", c.reach_scale, 1e-6, 10);
  f.field("min_reachability", c.min_reachability, -10, 10);
  f.field("rotation_weight", c.rotation_weight, 0, 10);
  f.field("reachability", c.reachability, {"ik", "learned"});
}

GraspSelector::GraspSelector(const GraspSelectionConfig& config, const ReachabilityModel* reachability,
                             const Pose& T_base_home_tcp)
    : config_(config), reachability_(reachability), home_(T_base_home_tcp) {}

std::vector<GraspSelector::Scored> GraspSelector::evaluate(const std::vector<GraspCandidate>& grasps) const {
  const GraspSelectionConfig& c = config_;
  std::vector<Scored> out;
  // Both flips of every grasp, scored by the reachability model in one batch.
  std::vector<Pose> poses;
  for (const GraspCandidate& g : grasps) {
    poses.push_back(g.T_base_grasp);
    poses.push_back(flippedGrasp(g.T_base_grasp));
  }
  std::vector<double> reach;
  if (reachability_) reachability_->scoreBatch(poses, reach);
  for (size_t i = 0; i < grasps.size(); ++i) {
    const GraspCandidate& g = grasps[i];
    std::optional<Scored> best;
    for (size_t flip = 0; flip < 2; ++flip) {
      const Pose& T = poses[2 * i + flip];
      double cost = c.w_score * std::max(c.min_score - g.score, 0.0) + c.w_home * poseDistance(T, home_, c.rotation_weight);
      if (previous_) cost += c.w_prev * poseDistance(T, previous_->T_base_grasp, c.rotation_weight);
      if (reachability_) {
        const double R = reach[2 * i + flip];
        if (R < c.min_reachability) continue;
        cost -= c.w_reach * R / c.reach_scale;
      }
      if (!best || cost < best->cost) best = Scored{{T, g.score, g.id, g.width}, cost};
    }
    if (best) out.push_back(*best);
  }
  // Ties broken by id, so the order never depends on the input's order.
  std::sort(out.begin(), out.end(), [](const Scored& a, const Scored& b) {
    return a.cost != b.cost ? a.cost < b.cost : a.grasp.id < b.grasp.id;
  });
  return out;
}

std::optional<GraspCandidate> GraspSelector::select(const std::vector<GraspCandidate>& grasps) {
  const std::vector<Scored> scored = evaluate(grasps);
  if (scored.empty()) return std::nullopt;
  previous_ = scored.front().grasp;
  return previous_;
}

std::vector<GraspCandidate> GraspSelector::ranked(const std::vector<GraspCandidate>& grasps) const {
  std::vector<GraspCandidate> out;
  for (const Scored& s : evaluate(grasps)) out.push_back(s.grasp);
  return out;
}

}  // namespace handover
