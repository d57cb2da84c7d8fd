#pragma once
// episode.json: the result of one episode. With timing = false the wall-clock parts are left out, so
// two runs of the same scenario, method and seed give identical text.
#include <nlohmann/json.hpp>

#include "benchmarks/harness/episode_runner.h"

namespace handover {

nlohmann::json toJson(const EpisodeResult& r, bool timing = true);
// One line for the terminal.
std::string summaryLine(const EpisodeResult& r);

}  // namespace handover
