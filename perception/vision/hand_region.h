#pragma once
// Where the hand, its forearm and an object in hand can be, given the body tracker's keypoints: a
// sphere around the palm joined to a capsule along the forearm (wrist to elbow). The segmentation looks
// only there, and a renderer need draw no more.
#include "controller/common/config_fields.h"
#include "perception/hand_observation.h"
#include "perception/rgbd_frame.h"

namespace handover {

struct HandRegionConfig {
  double palm_radius = 0.3;      // m around the palm: the fingers and the largest objects held
  double forearm_radius = 0.1;   // m around the wrist-elbow segment
};
void fields(ConfigFields& f, HandRegionConfig& c);

// Whether p (base frame) lies in the region of a tracked hand, grown by `margin`.
bool inHandRegion(const HandRegionConfig& c, const HandObservation& hand, const Eigen::Vector3d& p, double margin = 0);
// The image rectangle of the region grown by `margin` (empty for an untracked hand).
PixelRect handRegionRect(const HandRegionConfig& c, const HandObservation& hand, const CameraIntrinsics& K,
                         const Pose& T_base_camera, double margin = 0);

}  // namespace handover
