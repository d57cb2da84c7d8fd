#pragma once
// episode.json: the result of one episode. With timing = false the wall-clock parts are left out, so
// two runs of the same scenario, method and seed give identical text.
#include <nlohmann/json.hpp>

#include "benchmarks/harness/episode_runner.h"
#include "benchmarks/harness/stored_result.h"

namespace handover {

nlohmann::json toJson(const EpisodeResult& r, bool timing = true);
// The keys (with their types) a suite's summary reads from an episode file: what a resumed file must have.
const std::vector<RequiredKey>& episodeRequiredKeys();
// One line for the terminal.
std::string summaryLine(const EpisodeResult& r);

}  // namespace handover
