#pragma once
// How reachable and manipulable a grasp pose is for the arm: larger is better, negative if no joint
// configuration reaches it. The paper learns this with an MLP; IkReachability computes it directly.
#include "controller/common/types.h"

namespace handover {

class ReachabilityModel {
 public:
  virtual ~ReachabilityModel() = default;
  virtual double score(const Pose& T_base_tcp) const = 0;
};

}  // namespace handover
