#pragma once
// Everything an episode's modules are configured with, with defaults; loaded strictly from YAML
// (sections episode, mppi, costs, task, selection, reactive, oracle; every key optional).
#include <memory>
#include <string>

#include "controller/baseline/reactive_policy.h"
#include "controller/common/yaml_reader.h"
#include "controller/mpc/mpc_config.h"
#include "controller/task/grasp_selector.h"
#include "controller/task/task_state_machine.h"
#include "sim/oracle_perception.h"

namespace handover {

struct ModuleRate {
  double rate_hz = 1;
  double latency_s = 0;  // the output of a call at t is used from t + latency
};

struct EpisodeConfig {
  double time_limit_s = 25.0;      // timeout (HandoverSim uses 13 s; the paper's baseline needs ~13 s)
  double no_grasp_s = 4.0;         // presented hand with no usable grasp this long: no_grasp
  ModuleRate body_tracking{15, 0.05};
  ModuleRate grasp_generation{5, 0.15};  // segmentation (9 Hz) and grasp generation, as one delay
  double hand_sphere_radius = 0.07;      // m, the hand as the MPC's sphere
  double tracker_noise = 0.003;          // m
  double place_hold_distance = 0.1;      // m: at opening, the object must be this close to the TCP
  MppiConfig mppi;
  std::shared_ptr<YamlReader> costs;     // cost-term overrides (cost_factory keys); null: defaults
  TaskConfig task;
  GraspSelectionConfig selection;
  ReactiveConfig reactive;
  OracleGraspConfig oracle;
};

EpisodeConfig loadEpisodeConfig(const std::string& path);
void load(const YamlReader& r, EpisodeConfig& c);

}  // namespace handover
