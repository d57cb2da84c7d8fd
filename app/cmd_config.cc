#include <iostream>
#include <memory>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/episode_config.h"

namespace handover::cli {

Command addConfig(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("config", "Every key of the run configuration as YAML: the defaults, or with the "
                                             "file's values (the file checked as every command checks it).");
  c->add_option("--config", *path, "run configuration (YAML)");
  return [path] {
    const EpisodeConfig config = path->empty() ? EpisodeConfig{} : loadEpisodeConfig(*path);
    std::cout << configToYamlText(config) << "\n";
    return 0;
  };
}

}  // namespace handover::cli
