#pragma once
// The human hand as body tracking reports it (15 Hz in the paper), in the robot base frame.
#include <optional>

#include "controller/common/types.h"

namespace handover {

struct HandObservation {
  double time = -1;  // s, when the image was taken; < 0: nothing observed yet
  bool tracked = false;
  Eigen::Vector3d p_base_hand = Eigen::Vector3d::Zero();  // palm centre
  std::optional<Eigen::Vector3d> p_base_wrist = std::nullopt;  // where the tracker reports them
  std::optional<Eigen::Vector3d> p_base_elbow = std::nullopt;
  std::optional<Eigen::Vector3d> p_base_handtip = std::nullopt;  // the middle fingertip (the SDK's HANDTIP)
  std::optional<Eigen::Vector3d> p_base_thumb = std::nullopt;    // the thumb tip
};

class HandTracker {
 public:
  virtual ~HandTracker() = default;
  virtual HandObservation observe(double t) = 0;
};

}  // namespace handover
