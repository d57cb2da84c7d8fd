#pragma once
// Everything an episode is configured with, with defaults: the simulated episode (section `episode`),
// the oracle perception (`oracle`) and the robot's pipeline (its sections, pipeline_config.h). Loaded
// strictly from YAML; scenes/config/defaults.yaml holds every key at its default.
#include <string>

#include "controller/common/config_fields.h"
#include "controller/pipeline/pipeline_config.h"
#include "controller/task/grasp_feasibility.h"
#include "perception/vision/vision_stack.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/sensors/skeleton_tracker.h"

namespace handover {

struct ModuleRate {
  double rate_hz = 1;
  double latency_s = 0;  // the output of a call at t is used from t + latency
};
void fields(ConfigFields& f, ModuleRate& c);

// HandoverSim's rules (Chao et al. 2022), for `--protocol handoversim`: success once the object, released
// by the human, is held by both fingers with the TCP within goal_radius_m of the goal (the task's place
// position) for goal_hold_s; failures hand contact at any force, object drop, timeout at time_limit_s from
// the episode's start (no no_grasp failure: a robot without a grasp times out).
struct HandoverSimConfig {
  double time_limit_s = 13.0;
  double goal_radius_m = 0.15;
  double goal_hold_s = 0.1;
};
void fields(ConfigFields& f, HandoverSimConfig& c);

struct EpisodeConfig {
  // paper: success once the object is placed (episode_runner.h); handoversim: HandoverSim's rules.
  std::string protocol = "paper";
  HandoverSimConfig handoversim;
  double time_limit_s = 25.0;      // timeout under the paper's protocol (the paper's baseline needs ~13 s)
  double no_grasp_s = 4.0;         // presented hand with no usable grasp this long: no_grasp
  // vision: the vision stack on rendered frames; oracle: simulator truth with noise.
  std::string perception = "vision";
  ModuleRate body_tracking{15, 0.05};
  ModuleRate segmentation{9, 0.05};      // vision: a frame is rendered and segmented at this rate
  ModuleRate grasp_generation{5, 0.15};  // oracle: segmentation and grasp generation as one delay
  int camera_width = 640, camera_height = 360;  // vision: the rendered frames
  double tracker_noise = 0.003;          // m, the oracle's joints
  double place_hold_distance = 0.1;      // m: at opening, the object must be this close to the TCP
  OracleGraspConfig oracle;
  FeasibilityConfig feasibility;         // which configurations can be done at all (feasibility.h)
  SkeletonTrackerConfig skeleton;        // vision: the simulated body tracker
  VisionConfig vision;
  PipelineConfig pipeline;               // the robot side
};
void fields(ConfigFields& f, EpisodeConfig& c);
// The timeout that applies: time_limit_s, or handoversim.time_limit_s under HandoverSim's protocol.
double effectiveTimeLimit(const EpisodeConfig& c);

// InputError naming the file and the key path for an unknown key, a wrong type or a value out of range.
EpisodeConfig loadEpisodeConfig(const std::string& path);
// Of every key's value (configToYamlText), so a file that sets a key to its default changes nothing; with
// selection.reachability learned, of the model file's bytes too (InputError if it is missing or malformed).
std::string configFingerprint(const EpisodeConfig& c);

}  // namespace handover
