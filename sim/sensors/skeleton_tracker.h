#pragma once
// A simulated body tracker in the manner of the Azure Kinect body tracking SDK, the sensor model of the
// paper's 15 Hz hand tracking. What is modelled: the SDK reports skeleton joints (here the hand's: palm
// centre, wrist, middle fingertip, thumb tip, and the elbow) from the depth stream with noise, and loses
// what the depth camera cannot see. The joints' true positions come from the scripted human; each is
// visible if the latest depth frame's nearest return around its pixel is not more than
// `occlusion_tolerance` in front of it (nothing opaque between the camera and the joint). Each joint is
// reported with an offset drawn once per episode (`bias`: the SDK's systematic error) plus jitter per
// frame, `jitter` when visible and `predicted_jitter` when occluded but predicted from the others; the
// hand is lost (not tracked) when none of palm, wrist and fingertip is visible, e.g. behind the robot's
// arm. All draws come from seeded streams (the fingertip's and the thumb's from their own, so that
// reporting them left the other joints' draws as they were).
#include <random>

#include "controller/common/config_fields.h"
#include "perception/hand_observation.h"
#include "perception/rgbd_frame.h"
#include "sim/mujoco/handover_world.h"

namespace handover {

struct SkeletonTrackerConfig {
  double bias = 0.008;                 // m per axis, fixed per episode and joint
  double jitter = 0.002;               // m per axis and frame, visible joints
  double predicted_jitter = 0.006;     // m per axis and frame, occluded joints predicted from visible ones
  double occlusion_tolerance = 0.05;   // m: a return this much in front of a joint hides it (joints lie up
                                       // to the forearm's 3 cm radius inside the body)
  int window = 2;                      // pixels around the joint's projection (a (2w+1)^2 patch)
};
void fields(ConfigFields& f, SkeletonTrackerConfig& c);

// Which of the hand's joints the last observation saw.
struct SkeletonVisibility {
  bool palm = false, wrist = false, tip = false, thumb = false;
  bool any() const { return palm || wrist || tip; }
};

class SkeletonTracker {
 public:
  SkeletonTracker(HandoverWorld& world, const SkeletonTrackerConfig& config, uint64_t seed);
  // The hand at time t (now), with visibility judged on `depth` (the latest frame; null: all visible).
  HandObservation observe(double t, const RgbdFrame* depth);
  const SkeletonVisibility& lastVisibility() const { return visibility_; }
  // The true palm centre the last observation was made of (for measuring the tracking error).
  const Eigen::Vector3d& lastTruth() const { return truth_; }

 private:
  bool visible(const RgbdFrame& frame, const Eigen::Vector3d& p_base) const;

  HandoverWorld& world_;
  SkeletonTrackerConfig config_;
  std::mt19937_64 rng_, rng_tips_;
  Eigen::Vector3d palm_wrist_, palm_elbow_, palm_tip_, palm_thumb_;  // in the palm frame
  Eigen::Vector3d bias_palm_, bias_wrist_, bias_elbow_, bias_tip_, bias_thumb_;
  SkeletonVisibility visibility_;
  Eigen::Vector3d truth_ = Eigen::Vector3d::Zero();
};

}  // namespace handover
