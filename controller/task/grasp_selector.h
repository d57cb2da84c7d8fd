#pragma once
// Picks one grasp with the baseline's cost (paper, Baselines; Yang et al. 2021):
//   C = w_s max(S_min - S_g, 0) + w_prev d(X_g, X_prev) + w_home d(X_g, X_home) - w_R R(X_g) / R_scale
// The paper writes w_s min(S_g - S_min, 0); as a cost to minimise it must penalise grasps scoring below
// S_min, so we use the hinge max(S_min - S_g, 0). R is "larger is better", so it enters with a minus.
// With a reachability model, grasps scoring below min_reachability are dropped first ("restrict the set
// to ones that are highly manipulable"). Each grasp is also considered turned 180 degrees about its
// approach axis (the same grasp for a parallel gripper), and the better of the two is kept.
#include <optional>
#include <vector>

#include "controller/common/config_fields.h"
#include "perception/grasp.h"
#include "controller/task/reachability.h"

namespace handover {

struct GraspSelectionConfig {
  double w_score = 10.0, min_score = 0.4;
  double w_prev = 1.0, w_home = 0.5;
  double w_reach = 1.0, reach_scale = 0.1;  // a typical weighted manipulability near the handover zone
  double min_reachability = 0.02;           // with a model: below this a grasp is not considered
  double rotation_weight = 0.2;             // m per rad in d(., .)
  // The -R methods' model: learned (the paper's: the shipped MLP, scenes/models/reachability.mlp, trained
  // by `handover train reachability`) or ik (IkReachability, solved per grasp).
  std::string reachability = "learned";
};
void fields(ConfigFields& f, GraspSelectionConfig& c);

class GraspSelector {
 public:
  // `reachability` may be null (methods without -R); it must outlive the selector.
  GraspSelector(const GraspSelectionConfig& config, const ReachabilityModel* reachability, const Pose& T_base_home_tcp);

  // The best grasp now, remembered as X_prev for the next call; nullopt if none qualifies.
  std::optional<GraspCandidate> select(const std::vector<GraspCandidate>& grasps);
  // Grasps that pass the filters, each in its better flip, best first (for the goal-set method).
  std::vector<GraspCandidate> ranked(const std::vector<GraspCandidate>& grasps) const;
  void reset() { previous_.reset(); }
  const std::optional<GraspCandidate>& previous() const { return previous_; }

 private:
  struct Scored {
    GraspCandidate grasp;
    double cost;
  };
  std::vector<Scored> evaluate(const std::vector<GraspCandidate>& grasps) const;

  GraspSelectionConfig config_;
  const ReachabilityModel* reachability_;
  Pose home_;
  std::optional<GraspCandidate> previous_;
};

}  // namespace handover
