#pragma once
// Temporally consistent grasps (the paper's temporally consistent grasp generation): grasps are kept in
// the object's frame, carried by the object's motion estimated from cloud to cloud (ICP, started from
// the tracked hand's motion), re-placed and re-scored on each new cloud, and given stable ids; new
// candidates join only where no kept grasp already is. A grasp that does not fit one cloud (the arm
// hides part of the object) is still reported, carried by the object's motion; one that fits no cloud
// for `forget_after` updates is forgotten. The selected grasp therefore does not jump between updates.
#include <vector>

#include "controller/common/config_fields.h"
#include "perception/grasp.h"
#include "perception/vision/cloud_grasp_sampler.h"

namespace handover {

struct GraspTrackerConfig {
  double icp_max_distance = 0.02;  // m between corresponding points
  int icp_iterations = 15;
  double same_grasp = 0.03;        // pose distance (m, 0.043 m per rad) under which two grasps are one
  int forget_after = 3;            // updates without fitting
  int max_grasps = 60;
};
void fields(ConfigFields& f, GraspTrackerConfig& c);

class GraspTracker {
 public:
  GraspTracker(const GraspTrackerConfig& config, const CloudGraspSampler& sampler);

  // One grasp generation update from the object's cloud (downsampled, with normals) and the hand's
  // points; `hand_motion` (base frame) starts the object's motion estimate. Returns the grasps that fit
  // now, best score first.
  std::vector<GraspCandidate> update(const GraspScene& scene, const Eigen::Vector3d& hand_motion);
  void reset();
  // The object's estimated pose (origin: its first cloud's centroid, axes: the base frame's then).
  const Pose& objectPose() const { return T_base_object_; }
  int keptGrasps() const { return static_cast<int>(kept_.size()); }

 private:
  struct Kept {
    int id;
    Pose T_object_grasp;
    double score, width;
    int misses;
  };
  GraspTrackerConfig config_;
  const CloudGraspSampler& sampler_;
  std::vector<Eigen::Vector3d> previous_;
  Pose T_base_object_ = Pose::Identity();
  std::vector<Kept> kept_;
  int next_id_ = 0;
  int updates_ = 0;
};

}  // namespace handover
