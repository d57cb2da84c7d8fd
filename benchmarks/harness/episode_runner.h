#pragma once
// One handover episode, headless and deterministic: a scenario, a method and a seed, run in simulated
// time by a multi-rate loop. Physics, the robot servo, the task state machine and the motion policy run
// every millisecond (the MPC re-plans every dt[0] = 20 ms inside its policy); body tracking and grasp
// generation run at their configured rates, and their outputs reach the task after their latencies.
//
// Times (s), from t0 = when the human's hand reaches the handover pose (end of its scripted approach):
//   approach_time: t0 -> the gripper starts closing in the attempt that succeeds;
//   total_time:    t0 -> the robot, holding the object alone, is back at the standoff.
// Success: the human released the object to the gripper, and the robot carried it to the place pose and
// opened there without dropping it. Failures: hand_contact (any robot-human contact), object_drop (it
// fell before being placed), no_grasp (a hand presented with no usable grasp for no_grasp_s), timeout.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"
#include "benchmarks/harness/motion_metrics.h"
#include "benchmarks/harness/stats.h"
#include "perception/rgbd_frame.h"
#include "sim/scenario/handover_events.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct ModuleTiming {
  std::string module;
  Stats ms;  // wall-clock milliseconds per call
};

// Body tracking over the episode: how often the hand was lost, with the robot between the camera and
// the palm (occluded) and without, and the palm's error when tracked.
struct TrackingStats {
  int frames = 0, occluded_frames = 0, clear_frames = 0;
  int dropouts_occluded = 0, dropouts_clear = 0;
  Stats error_m;
};

// Segmentation IoU of the frames the vision stack segmented with a tracked hand, by what the robot was
// doing: waiting (the hand presented, the robot at home) or approaching.
struct SegmentationStats {
  int frames_waiting = 0, frames_approaching = 0;
  double hand_iou_waiting = 0, object_iou_waiting = 0;  // means
  double hand_iou_approaching = 0, object_iou_approaching = 0;
};

struct EpisodeResult {
  std::string scenario, method;
  std::string motion;      // the method's motion (methods.h motionName): a renamed method is not resumed
  std::string perception;  // vision | oracle
  uint64_t seed = 0;
  // What produced it: the effective configuration, the scenario's files (fingerprint.h), the program.
  std::string config_fingerprint, scenario_fingerprint, version;
  bool success = false;
  std::string failure;  // empty on success
  double approach_time_s = -1, total_time_s = -1;
  std::string protocol = "paper";  // paper | handoversim (episode_config.h)
  // HandoverSim's times: execution = simulated time from the episode's start to success (under its
  // protocol; -1 otherwise), planning = the robot's wall-clock compute (perception, task, motion; not the
  // simulator's physics and rendering).
  double execution_time_s = -1, planning_time_s = 0;
  int grasp_attempts = 0;
  Stats tcp_speed, tcp_acc, tcp_jerk;  // m/s, m/s^2, m/s^3 while the robot works (from Approach on)
  std::array<Stats, kMotionPhases> tcp_jerk_by_phase;  // the same jerk per MotionPhase (count 0: none)
  double min_hand_distance_m = 0;      // robot collision spheres to the hand's surface
  double occluded_fraction = 0;        // body-tracking frames with the camera-palm line blocked by the robot
  std::vector<HandoverEvent> events;
  std::vector<ContactEpisode> contacts;  // robot-human contact: links, human geoms, peak force
  TrackingStats tracking;
  SegmentationStats segmentation;  // with EpisodeOptions::measure_segmentation
  std::vector<ModuleTiming> compute;
  double sim_time_s = 0, wall_time_s = 0;
  int rejected_commands = 0;
  std::string task_log;  // state transitions with times
};

// A viewer-camera frame at 30 fps of simulated time, with the time (s) and the task's state.
using FrameSink = std::function<void(const RgbdFrame& frame, double t_s, const char* state)>;

struct EpisodeOptions {
  std::string record_path;  // MP4 from a viewer camera; empty: no video
  FrameSink frame_sink;     // also handed every frame of the viewer camera (the side-by-side video)
  int video_width = 640, video_height = 360;
  // Vision: also render the renderer's segmentation of every frame and measure the masks against it
  // (a second render pass; for the perception benchmark, not for timing).
  bool measure_segmentation = false;
  // Vision: every frame the vision stack saw and every body-tracking output, written to this folder
  // (frame_recording.h) for `handover robot --frames`; empty: none.
  std::string record_frames_dir;
};

// Throws InputError (the scenario file, the key) if the scenario's hand or object, at the handover pose,
// at rest or anywhere on the approach between them, overlaps the robot standing at home (its collision
// spheres), or on the approach dips into the table top (approach_clearance.h).
void checkScenarioClearOfRobot(const Scenario& scenario);

// Throws InputError for an unknown method or bad configuration.
EpisodeResult runEpisode(const Scenario& scenario, const std::string& method, uint64_t seed,
                         const EpisodeConfig& config, const EpisodeOptions& options = {});

}  // namespace handover
