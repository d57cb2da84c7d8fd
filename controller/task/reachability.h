#pragma once
// How reachable and manipulable a grasp pose is for the arm: larger is better, negative if no joint
// configuration reaches it. The paper learns this with an MLP; IkReachability computes it directly.
#include <vector>

#include "controller/common/types.h"

namespace handover {

class ReachabilityModel {
 public:
  virtual ~ReachabilityModel() = default;
  virtual double score(const Pose& T_base_tcp) const = 0;
  // Every pose's score, in order (a learned model scores them in one pass).
  virtual void scoreBatch(const std::vector<Pose>& poses, std::vector<double>& scores) const {
    scores.resize(poses.size());
    for (size_t i = 0; i < poses.size(); ++i) scores[i] = score(poses[i]);
  }
};

}  // namespace handover
