#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/write_file.h"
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
  // Output folders are checked before the episode is simulated, not after.
  if (args.has("record")) {
    options.record_path = args.text("record");
    const std::filesystem::path p(options.record_path);
    checkWritableDir(p.has_parent_path() ? p.parent_path() : std::filesystem::path("."));
  }
  if (args.has("out")) checkWritableDir(args.text("out"));
  const EpisodeResult result = runEpisode(scenario, method, static_cast<uint64_t>(seed), config, options);
  if (args.has("out")) writeWhole(std::filesystem::path(args.text("out")) / "episode.json", toJson(result).dump(2) + "\n");
  std::cout << summaryLine(result) << "\n";
  return result.success ? 0 : 1;
}

}  // namespace handover::cli
