#include <iostream>
#include <memory>

#include "app/commands.h"
#include "benchmarks/harness/feasibility.h"
#include "controller/common/scenes_dir.h"

namespace handover::cli {

namespace {
struct FeasibilityOptions {
  std::string scenario, config;
};
}  // namespace

Command addFeasibility(CLI::App& app) {
  auto o = std::make_shared<FeasibilityOptions>();
  CLI::App* c = app.add_subcommand(
      "feasibility",
      "Whether any grasp of the scenario at its handover pose (both flips) has a collision-free IK solution inside the "
      "joint limits at its standoff and along the straight line in (JSON). Exit 1 if none has.");
  c->add_option("--scenario", o->scenario, "scenario file (scenes/scenarios/*.yaml)")->required();
  c->add_option("--config", o->config, "run configuration (YAML): its feasibility, oracle and task sections");
  return [o] {
    const Scenario scenario = loadScenario(o->scenario, scenesDir());
    const EpisodeConfig config = o->config.empty() ? EpisodeConfig{} : loadEpisodeConfig(o->config);
    const ScenarioFeasibility f = scenarioFeasibility(scenario, config);
    nlohmann::json j = toJson(f);
    j["scenario"] = scenario.name;
    std::cout << j.dump(2) << "\n";
    return f.feasible ? 0 : 1;
  };
}

}  // namespace handover::cli
