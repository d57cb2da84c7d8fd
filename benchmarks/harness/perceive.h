#pragma once
// The vision stack once, on the frame at a scenario's handover pose (the robot holding still at home):
// what `handover perceive` writes and the perception benchmark measures.
#include <vector>

#include "benchmarks/harness/episode_config.h"
#include "perception/vision/vision_stack.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct PerceiveResult {
  RgbdFrame frame;                   // colour, depth and the renderer's segmentation
  std::vector<std::string> geom_names;
  Pose T_base_camera = Pose::Identity();
  HandObservation hand;
  double tracking_error_m = -1;      // reported palm to true palm, when tracked
  SegmentedFrame segmented;
  GraspScene cloud;                  // the object's cloud and the hand's points grasps were made on
  std::vector<GraspCandidate> grasps;  // best first
  std::vector<int> held;             // per grasp with execute: 1 if its trial held, 0 if not
  std::vector<int> hand_contact;     // per grasp with execute: the gripper touched the human
  double hand_iou = 0, object_iou = 0;
  double render_ms = 0, tracking_ms = 0;
  VisionTimings ms;
};

// At time `at` (< 0: the hand reaching its handover pose), `width` x `height` pixels. With `execute`,
// every grasp is tried in simulation (grasp_trial.h).
PerceiveResult perceiveAt(const Scenario& scenario, const EpisodeConfig& config, int width, int height, double at, bool execute);

}  // namespace handover
