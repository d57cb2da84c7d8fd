#pragma once
// The hand's skeleton joints as a body tracker reports them (the Azure Kinect SDK's WRIST, ELBOW,
// HANDTIP, THUMB), in the palm frame of a posed hand: what both simulated trackers observe.
#include <string>

#include "controller/common/types.h"
#include "sim/scenario/hand_model.h"

namespace handover {

struct HandKeypoints {
  Eigen::Vector3d wrist, elbow;  // the palm's back edge, and the forearm's far end
  Eigen::Vector3d tip, thumb;    // the middle fingertip and the thumb tip in the grip
};

HandKeypoints handKeypoints(const HandModel& hand, const std::string& grip);

}  // namespace handover
