#pragma once
// A scenario's feasibility (sim/oracle/scenario_feasibility.h) with the run configuration's settings, the
// project's Panda model and the default scene's table; and as JSON.
#include <nlohmann/json.hpp>

#include "benchmarks/harness/episode_config.h"
#include "sim/oracle/scenario_feasibility.h"

namespace handover {

ScenarioFeasibility scenarioFeasibility(const Scenario& scenario, const EpisodeConfig& config);
nlohmann::json toJson(const ScenarioFeasibility& f);

}  // namespace handover
