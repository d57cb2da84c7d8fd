#pragma once
// A suite's figures as HandoverSim reports them (its protocol, episode_config.h): success rate, the mean
// execution, planning and total time of the successful episodes, and the share of each failure, beside
// its published row for Yang et al. 2021 (s0 split: 64.6% success, 4.86 s execution, 0.04 s planning).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"

namespace handover {

// Episodes (their JSON, episode_json.h) per method, and the methods' order: summary.md's section.
// The rules' figures are the configuration's.
std::string handoverSimSection(const std::vector<std::string>& methods,
                               const std::map<std::string, std::vector<const nlohmann::json*>>& episodes,
                               const HandoverSimConfig& rules = {});

}  // namespace handover
