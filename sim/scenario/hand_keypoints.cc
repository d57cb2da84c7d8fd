#include "sim/scenario/hand_keypoints.h"

namespace handover {

HandKeypoints handKeypoints(const HandModel& hand, const std::string& grip) {
  const Eigen::Vector3d& h = hand.palm_half_extents;
  HandKeypoints k;
  k.wrist = Eigen::Vector3d(-h.x(), 0, -h.z());
  k.elbow = Eigen::Vector3d(-h.x() - hand.forearm_length, 0, -h.z());
  k.tip = k.thumb = Eigen::Vector3d(h.x(), 0, -h.z());
  for (const HandPrimitive& p : hand.posed(grip)) {
    if (p.name == "middle3") k.tip = p.to;
    if (p.name == "thumb3") k.thumb = p.to;
  }
  return k;
}

}  // namespace handover
