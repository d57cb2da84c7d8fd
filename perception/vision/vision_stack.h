#pragma once
// The paper's vision pipeline after body tracking, on RGBD frames: hand and object segmentation (9 Hz),
// the object's point cloud in the base frame (outliers removed, downsampled, normals), and temporally
// consistent grasps from it (5 Hz). It sees only frames with their calibration, the robot's joint state
// and the body tracker's output; the same code would run on a real camera's frames.
#include <string>
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/kinematics/urdf_model.h"
#include "perception/grasp.h"
#include "perception/vision/cloud_grasp_sampler.h"
#include "perception/vision/grasp_tracker.h"
#include "perception/vision/hand_object_segmenter.h"
#include "perception/vision/robot_body_model.h"

namespace handover {

struct VisionConfig {
  SegmentationConfig segmentation;
  double voxel = 0.008;           // m: the object's cloud is downsampled to one point per cell
  double outlier_radius = 0.02;   // m: points with fewer than outlier_neighbours others this close go
  int outlier_neighbours = 3;
  double normal_radius = 0.02;    // m, neighbourhood of the surface normals
  double hidden_hand_depth = 0.1; // m behind the hand's visible surface that may still be hand
  int min_cloud_points = 20;      // fewer: no grasps from this frame
  CloudGraspConfig grasps;
  GraspTrackerConfig tracking;
};
void fields(ConfigFields& f, VisionConfig& c);

// One frame's segmentation, for grasp generation.
struct SegmentedFrame {
  double time = -1;
  Segmentation segmentation;
  Eigen::Vector3d palm = Eigen::Vector3d::Zero();    // the tracked palm the frame was cut around
  CameraIntrinsics intrinsics;
  Pose T_base_camera = Pose::Identity();  // normals face the camera; hidden hand lies behind its surface
  bool hand_tracked = false;
};



// Compute per call, ms.
struct VisionTimings {
  double segmentation = 0, cloud = 0, grasps = 0;
};

class VisionStack {
 public:
  // `arm_joints`: the URDF joints in the order of RobotState::q.
  VisionStack(const VisionConfig& config, const UrdfModel& urdf, const std::vector<std::string>& arm_joints);

  // Segmentation of one frame (9 Hz), with the robot's joint state and the tracker's latest hand.
  void segment(const RgbdFrame& frame, const Vec7& q, double gripper_width, const HandObservation& hand, SegmentedFrame& out);
  // The object's cloud of a segmented frame, and grasps on it (5 Hz; empty where there is no cloud); ids
  // stable across calls.
  std::vector<GraspCandidate> grasps(const SegmentedFrame& frame);
  const GraspScene& lastCloud() const { return cloud_; }
  void reset();

  const VisionTimings& lastTimings() const { return timings_; }
  const VisionConfig& config() const { return config_; }
  const GraspTracker& tracker() const { return tracker_; }

 private:
  VisionConfig config_;
  RobotBodyModel robot_;
  HandObjectSegmenter segmenter_;
  CloudGraspSampler sampler_;
  GraspTracker tracker_;
  Eigen::Vector3d last_palm_ = Eigen::Vector3d::Zero();
  bool have_palm_ = false;
  VisionTimings timings_;
  GraspScene cloud_;
};

}  // namespace handover
