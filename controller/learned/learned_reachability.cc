#include "controller/learned/learned_reachability.h"

#include "controller/common/input_error.h"
#include "controller/learned/pose_features.h"

namespace handover {

LearnedReachability LearnedReachability::load(const std::string& path) {
  Mlp net = Mlp::load(path, "reachability");
  const int n = poseFeatureCount(net.encoding());
  if (n == 0) throw InputError(path, "encoding", "unknown encoding '" + net.encoding() + "' (rpy or rot6d)");
  if (net.inputs() != n)
    throw InputError(path, "layers", "the " + net.encoding() + " encoding has " + std::to_string(n) + " inputs, the network " +
                                         std::to_string(net.inputs()));
  return LearnedReachability(std::move(net));
}

LearnedReachability::LearnedReachability(Mlp net) : net_(std::move(net)), lanes_(net_) {}

double LearnedReachability::score(const Pose& T) const {
  std::vector<double> s;
  scoreBatch({T}, s);
  return s[0];
}

void LearnedReachability::scoreBatch(const std::vector<Pose>& poses, std::vector<double>& scores) const {
  const int n = static_cast<int>(poses.size());
  x_.resize(net_.inputs(), n);
  for (int i = 0; i < n; ++i) poseFeatures(net_.encoding(), poses[i], x_.col(i).data());
  lanes_.forward(x_, scores);
}

std::string shippedReachabilityModel(const std::string& scenes_dir) { return scenes_dir + "/models/reachability.mlp"; }

}  // namespace handover
