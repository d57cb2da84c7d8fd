#pragma once
// Perception from simulator truth, behind the same interfaces a camera pipeline implements:
//  - OracleGraspSource: antipodal grasps on the object's true geometry, moved with its true pose plus
//    seeded pose noise, without those where the open gripper would touch the human hand or the table, or
//    that approach from behind the object; a grasp once accepted stays offered until it has failed those
//    checks `forget_after` updates in a row, as the camera's grasp tracker keeps a grasp until it has not
//    fitted the cloud that often (the noise alone would make a grasp near a limit flicker in and out);
//  - OracleHandTracker: the palm centre, wrist, elbow, middle fingertip and thumb tip with seeded noise
//    (body tracking).
#include <random>
#include <vector>

#include "perception/grasp_source.h"
#include "perception/hand_observation.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/oracle/open_gripper_clearance.h"
#include "sim/mujoco/handover_world.h"
#include "sim/scenario/hand_keypoints.h"
#include "sim/scenario/shape_distance.h"

namespace handover {

struct OracleGraspConfig {
  double position_noise = 0.003;  // m, per axis, one draw per update for the whole object
  double rotation_noise = 0.02;   // rad, per axis
  double hand_clearance = 0.015;  // m between the open gripper and the hand
  double table_clearance = 0.01;  // m above the table top
  // Grasps approached from behind the object (from the human's side, back toward the robot) are dropped:
  // the approach axis's component along the horizontal direction from the robot base to the grasp must be
  // at least this (top-down grasps have 0).
  double min_outward_approach = -0.2;
  int forget_after = 3;  // updates failing the checks (1: only what passes this update)
  GraspSamplingConfig sampling;
  OpenGripperLimits limits() const { return {hand_clearance, table_clearance, min_outward_approach}; }
};
void fields(ConfigFields& f, OracleGraspConfig& c);

class OracleGraspSource final : public GraspSource {
 public:
  // `world` must outlive the source.
  OracleGraspSource(HandoverWorld& world, const OracleGraspConfig& config, uint64_t seed);
  std::vector<GraspCandidate> generate(double t) override;
  int graspsOnObject() const { return static_cast<int>(grasps_.size()); }

 private:
  HandoverWorld& world_;
  OracleGraspConfig config_;
  GripperGeometry gripper_;
  std::vector<ObjectGrasp> grasps_;
  std::vector<int> misses_;  // per grasp: updates in a row it failed the checks since offered; -1: not offered
  OpenGripperClearance clearance_;
  PosedHand hand_;
  std::mt19937_64 rng_;
};

class OracleHandTracker final : public HandTracker {
 public:
  OracleHandTracker(HandoverWorld& world, double noise, uint64_t seed);
  HandObservation observe(double t) override;

 private:
  HandoverWorld& world_;
  double noise_;
  std::mt19937_64 rng_, rng_joints_;  // the palm's noise; the other joints' (their own stream)
  HandKeypoints keypoints_;          // palm frame
};

}  // namespace handover
