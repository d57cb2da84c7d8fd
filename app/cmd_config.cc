#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/episode_config.h"

namespace handover::cli {

int runConfig(int argc, char** argv) {
  const Args args(argc, argv, 2, {"config"});
  const EpisodeConfig config = args.has("config") ? loadEpisodeConfig(args.text("config")) : EpisodeConfig{};
  std::cout << configToYamlText(config) << "\n";
  return 0;
}

}  // namespace handover::cli
