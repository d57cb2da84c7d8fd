#pragma once
// Benchmark suites: the paper's protocol over scenario files. Every (scenario, method) configuration is
// tried with seeds 1, 2, ... until it has `successes` successes or `max_trials` trials. Episodes run in
// parallel (one thread each, `jobs` at once); each writes OUT/episodes/SCENARIO/METHOD/seed_N.json
// whole (written, then renamed), so an interrupted suite rerun with the same OUT skips what is done: a
// file is reused if it is complete and from the same configuration and scenario files (stored_result.h);
// an OUT holding episodes of another configuration is refused (InputError naming it).
// At the end OUT/summary.csv, OUT/summary.md (per method) and OUT/configurations.csv (per scenario and
// method: the household-object table) are written.
#include <functional>
#include <string>
#include <vector>

#include "benchmarks/harness/episode_config.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct SuiteOptions {
  std::string suite;                 // location | rotation | household | smoke
  std::vector<std::string> methods;  // empty: all
  int max_trials = 5;
  int successes = 3;
  int jobs = 1;
  std::string out;
  bool progress = true;              // a live line on stderr
  double yardstick_step_s = 0;       // > 0: print the suite's estimate (suite_estimate.h) before it runs
};

// The scenario files of a suite, sorted; throws InputError for an unknown suite.
std::vector<std::string> suiteScenarios(const std::string& suite, const std::string& scenes_dir);
// The same, loaded (loadScenario).
std::vector<Scenario> loadSuiteScenarios(const std::string& suite, const std::string& scenes_dir);
std::string suiteNames();

struct SuiteReport {
  int episodes_run = 0, episodes_reused = 0;
  int episodes_redone = 0;  // files found but not reused (incomplete, about something else): said on stderr
  double wall_time_s = 0, sim_time_s = 0;  // of the episodes run now
};

SuiteReport runSuite(const SuiteOptions& options, const EpisodeConfig& config);

}  // namespace handover
