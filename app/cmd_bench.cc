#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/perception_suite.h"
#include "benchmarks/harness/suite.h"
#include "benchmarks/harness/yardstick_scene.h"
#include "controller/common/write_file.h"
#include "controller/pipeline/methods.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

namespace {
struct BenchOptions {
  std::string suite, out, config, perception, protocol, reachability, contact;
  std::string methods;  // comma-separated; unset: all
  int trials = 0, successes = 0;  // 0: the suite's default
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
};
}  // namespace

Command addBench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* c = app.add_subcommand("bench", "A benchmark suite, the paper's protocol: trials per configuration until "
                                            "--successes successes (at most --trials), episodes in parallel; resumable "
                                            "(rerun with the same --out). Writes OUT/summary.md, summary.csv, "
                                            "configurations.csv and one JSON per episode.");
  c->add_option("--suite", o->suite, "location, rotation, household, smoke or perception")->required();
  c->add_option("--out", o->out, "results folder")->required();
  CLI::Option* methods = c->add_option("--methods", o->methods, "comma-separated methods (default: mpc, mpc-r, mpc-goalset, yang2021, yang2021-r; also attractor, attractor-r)");
  c->add_option("--trials", o->trials, "at most this many trials per configuration (default 5; smoke: 1)")
      ->check(CLI::Range(1, 1000));
  c->add_option("--successes", o->successes, "stop a configuration at this many successes (default min(3, trials))")
      ->check(CLI::Range(1, 1000));
  c->add_option("--jobs", o->jobs, "episodes at once")->capture_default_str()->check(CLI::Range(1, 256));
  c->add_option("--config", o->config, "run configuration (YAML)");
  c->add_option("--perception", o->perception, "vision or oracle; default: the configuration's")
      ->check(CLI::IsMember({"vision", "oracle"}));
  c->add_option("--protocol", o->protocol, "paper (success once placed) or handoversim (HandoverSim's rules: success held near the goal, 13 s timeout); default: the configuration's; handoversim runs --trials 3 --successes 3 unless given, a fixed number of trials")
      ->check(CLI::IsMember({"paper", "handoversim"}));
  c->add_option("--reachability", o->reachability, "the -R methods' reachability model: ik (solved per grasp) or learned (the shipped MLP); default: the configuration's")->check(CLI::IsMember({"ik", "learned"}));
  c->add_option("--contact", o->contact, "the Grasp state's contact detector: threshold (the wrist force) or learned (the shipped temporal conv net); default: the configuration's")->check(CLI::IsMember({"threshold", "learned"}));
  c->add_flag("--quiet", o->quiet, "no progress line");
  return [o, methods] {
    SuiteOptions s;
    s.suite = o->suite;
    suiteScenarios(s.suite, scenesDir());  // unknown suite: exit 2 before any work
    if (methods->count()) {
      // Each method once: a repeated name would run and count its episodes twice (two workers, one file).
      if (o->methods.empty()) throw UsageError("--methods '': no method named (leave the option out for the default five)");
      for (const std::string& m : parseNames("--methods", o->methods)) {
        const std::string name = methodByName(m, "--methods").name;
        if (std::find(s.methods.begin(), s.methods.end(), name) != s.methods.end())
          throw UsageError("--methods '" + o->methods + "': " + name + " named twice");
        s.methods.push_back(name);
      }
    }
    EpisodeConfig config;
    if (!o->config.empty()) config = loadEpisodeConfig(o->config);
    if (!o->perception.empty()) config.perception = o->perception;
    if (!o->protocol.empty()) config.protocol = o->protocol;
    if (!o->reachability.empty()) config.pipeline.selection.reachability = o->reachability;
    if (!o->contact.empty()) config.pipeline.contact.detector = o->contact;
    // HandoverSim's rate is over every trial: stopping at the third success would bias it upwards.
    const bool fixed_trials = config.protocol == "handoversim";
    s.max_trials = o->trials ? o->trials : (s.suite == "smoke" ? 1 : fixed_trials ? 3 : 5);
    s.successes = o->successes ? o->successes : fixed_trials ? s.max_trials : std::min(3, s.max_trials);
    if (s.successes > s.max_trials)
      throw UsageError("--successes " + std::to_string(s.successes) + ": more than --trials " + std::to_string(s.max_trials));
    s.jobs = o->jobs;
    s.out = o->out;
    s.progress = !o->quiet;
    checkWritableDir(s.out);  // every input checked first; the folder before any episode, not after the first
    if (s.suite == "perception") {
      PerceptionSuiteOptions p;
      p.out = s.out;
      p.jobs = s.jobs;
      p.progress = s.progress;
      if (!s.methods.empty()) p.method = s.methods.front();
      const PerceptionSuiteReport r = runPerceptionSuite(p, config);
      std::cout << "perception: " << r.scenarios_run << " scenarios run, " << r.scenarios_reused << " reused; " << s.out
                << "/summary.md, summary.csv\n";
      return 0;
    }
    s.yardstick_step_s = measureYardstickStep(0.2);  // for the estimate printed before the suite runs
    const SuiteReport r = runSuite(s, config);
    std::cout << s.suite << ": " << r.episodes_run << " episodes run, " << r.episodes_reused << " reused; " << s.out
              << "/summary.md, summary.csv, configurations.csv";
    if (r.wall_time_s > 0) std::cout << "; " << r.sim_time_s / r.wall_time_s << " simulated s per wall s per episode";
    std::cout << "\n";
    return 0;
  };
}

}  // namespace handover::cli
