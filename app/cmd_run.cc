#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/episode_json.h"
#include "controller/pipeline/methods.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

int runRun(int argc, char** argv) {
  const Args args(argc, argv, 2, {"scenario", "method", "seed", "out", "record", "config", "perception"});
  const Scenario scenario = loadScenario(args.text("scenario"), scenesDir());
  const std::string method = args.text("method");
  methodByName(method);  // fail before any work
  const int seed = args.integer("seed", 1, 0, 1 << 30);
  EpisodeConfig config;
  if (args.has("config")) config = loadEpisodeConfig(args.text("config"));
  if (args.has("perception")) config.perception = perceptionOption(args.text("perception"));
  EpisodeOptions options;
  if (args.has("record")) {
    options.record_path = args.text("record");
    const std::filesystem::path p(options.record_path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  }
  const EpisodeResult result = runEpisode(scenario, method, static_cast<uint64_t>(seed), config, options);
  if (args.has("out")) {
    const std::filesystem::path dir = args.text("out");
    std::filesystem::create_directories(dir);
    // Written whole, then renamed: an interrupted run never leaves a partial episode.json.
    const std::filesystem::path tmp = dir / "episode.json.tmp";
    std::ofstream(tmp.string()) << toJson(result).dump(2) << "\n";
    std::filesystem::rename(tmp, dir / "episode.json");
  }
  std::cout << summaryLine(result) << "\n";
  return result.success ? 0 : 1;
}

}  // namespace handover::cli
