#include <algorithm>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "controller/pipeline/methods.h"
#include "benchmarks/harness/perception_suite.h"
#include "benchmarks/harness/suite.h"
#include "benchmarks/harness/write_file.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

int runBench(int argc, char** argv) {
  const Args args(argc, argv, 2, {"suite", "methods", "trials", "successes", "jobs", "out", "config", "quiet", "perception"});
  SuiteOptions o;
  o.suite = args.text("suite");
  suiteScenarios(o.suite, scenesDir());  // unknown suite: exit 2 before any work
  if (args.has("methods")) {
    // Each method once: a repeated name would run and count its episodes twice (two workers, one file).
    const std::string list = args.text("methods");
    std::stringstream ss(list);
    for (std::string m; std::getline(ss, m, ',');) {
      const std::string name = methodByName(m, "--methods").name;
      if (std::find(o.methods.begin(), o.methods.end(), name) != o.methods.end())
        throw UsageError("--methods '" + list + "': " + name + " named twice");
      o.methods.push_back(name);
    }
    if (o.methods.empty()) throw UsageError("--methods '" + list + "': no method named (leave the option out for all five)");
  }
  o.max_trials = args.integer("trials", o.suite == "smoke" ? 1 : 5, 1, 1000);
  o.successes = args.integer("successes", std::min(3, o.max_trials), 1, o.max_trials);
  o.jobs = args.integer("jobs", static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), 1, 256);
  o.out = args.text("out");
  o.progress = args.integer("quiet", 0, 0, 1) == 0;
  EpisodeConfig config;
  if (args.has("config")) config = loadEpisodeConfig(args.text("config"));
  if (args.has("perception")) config.perception = perceptionOption(args.text("perception"));
  checkWritableDir(o.out);  // every input checked first; the folder before any episode, not after the first
  if (o.suite == "perception") {
    PerceptionSuiteOptions p;
    p.out = o.out;
    p.jobs = o.jobs;
    p.progress = o.progress;
    if (!o.methods.empty()) p.method = o.methods.front();
    const PerceptionSuiteReport r = runPerceptionSuite(p, config);
    std::cout << "perception: " << r.scenarios_run << " scenarios run, " << r.scenarios_reused << " reused; " << o.out
              << "/summary.md, summary.csv\n";
    return 0;
  }
  const SuiteReport r = runSuite(o, config);
  std::cout << o.suite << ": " << r.episodes_run << " episodes run, " << r.episodes_reused << " reused; "
            << o.out << "/summary.md, summary.csv, configurations.csv";
  if (r.wall_time_s > 0) std::cout << "; " << r.sim_time_s / r.wall_time_s << " simulated s per wall s per episode";
  std::cout << "\n";
  return 0;
}

}  // namespace handover::cli
