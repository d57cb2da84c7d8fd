#pragma once
// What `handover robot` writes to OUT/episode.json: the task log and times as `run` writes them, how the
// session ended, and the program's own counts (refusals, late plans, the loop's timing).
#include <string>

#include <nlohmann/json.hpp>

#include "app/robot/robot_session.h"

namespace handover {

struct RobotRunInfo {
  std::string backend, method, frames, config_fingerprint, version;
  double speed_scale = 1;
  bool dry_run = false, wall_clock = false, lockstep = true;
  uint64_t seed = 0;
};

nlohmann::json robotEpisodeJson(const RobotRunInfo& info, const RobotSession& session, const HandoverPipeline& pipeline);

}  // namespace handover
