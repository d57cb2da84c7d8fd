#pragma once
// The perception benchmark over every shipped scenario (`handover bench --suite perception`):
//  1. the vision stack on the frame at the handover pose: hand and object IoU against the renderer's
//     masks, the grasps, each grasp executed in simulation (grasp_trial.h);
//  2. an episode with vision perception whose frames are measured against the renderer: IoU while the
//     robot waits and while it approaches (its arm in view), tracking error and dropouts with and
//     without the robot between the camera and the palm;
//  3. the same episode unmeasured with vision and with oracle perception: wall time of both and each
//     module's compute.
// Writes OUT/scenarios/NAME.json (reused by a rerun), OUT/summary.md and OUT/summary.csv.
#include <string>

#include "benchmarks/harness/episode_config.h"

namespace handover {

struct PerceptionSuiteOptions {
  std::string out;
  std::string method = "mpc";  // of the episodes
  int jobs = 1;
  bool progress = true;
};

struct PerceptionSuiteReport {
  int scenarios_run = 0, scenarios_reused = 0;
};

PerceptionSuiteReport runPerceptionSuite(const PerceptionSuiteOptions& options, const EpisodeConfig& config);

}  // namespace handover
