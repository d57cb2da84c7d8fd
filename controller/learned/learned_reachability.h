#pragma once
// The paper's learned reachability: an MLP over the grasp pose predicting what IkReachability computes
// (the best joint-limit weighted manipulability over the arm's redundancy; minus the pose distance
// where no IK solution exists). Scores a batch of grasps in one pass.
#include <string>
#include <vector>

#include "controller/learned/mlp.h"
#include "controller/learned/mlp_lanes.h"
#include "controller/task/reachability.h"

namespace handover {

class LearnedReachability final : public ReachabilityModel {
 public:
  // InputError naming the file for a missing, malformed, truncated or wrong-shaped model.
  static LearnedReachability load(const std::string& path);
  explicit LearnedReachability(Mlp net);

  double score(const Pose& T_base_tcp) const override;
  // Scores of every pose, in order; allocation-free after the first call with a batch of its size.
  void scoreBatch(const std::vector<Pose>& poses, std::vector<double>& scores) const override;

  const Mlp& net() const { return net_; }

 private:
  Mlp net_;
  MlpLanes lanes_;  // the fast path scoreBatch runs (Mlp::forward is its reference)
  mutable Mlp::Matrix x_;
};

// The shipped model: scenes/models/reachability.mlp under the scenes folder.
std::string shippedReachabilityModel(const std::string& scenes_dir);

}  // namespace handover
