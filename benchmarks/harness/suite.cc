#include "benchmarks/harness/suite.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "benchmarks/harness/bootstrap.h"
#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/feasibility.h"
#include "benchmarks/harness/handoversim_summary.h"
#include "benchmarks/harness/program_version.h"
#include "benchmarks/harness/progress_line.h"
#include "benchmarks/harness/stored_result.h"
#include "benchmarks/harness/suite_estimate.h"
#include "controller/common/write_file.h"
#include "controller/common/fingerprint.h"
#include "controller/pipeline/methods.h"
#include "controller/common/input_error.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Config {
  std::string scenario_path, scenario, method;
  bool feasible = true;  // some grasp can be reached (feasibility.h): failures here are the method's
  std::vector<nlohmann::json> results;  // in seed order
  int successes() const {
    int n = 0;
    for (const auto& r : results) n += r["success"].get<bool>();
    return n;
  }
};

fs::path episodePath(const std::string& out, const Config& c, int seed) {
  return fs::path(out) / "episodes" / c.scenario / c.method / ("seed_" + std::to_string(seed) + ".json");
}

std::string minutes(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}
double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return v.empty() ? NAN : 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

struct Aggregate {
  int configs = 0, episodes = 0, successes = 0;
  int feasible_configs = 0, feasible_episodes = 0, feasible_successes = 0;
  int contact_episodes = 0;   // with any robot-human contact
  double peak_force_n = 0;    // the largest robot-human contact force of any episode
  std::vector<double> approach, total, jerk_median, speed_median, min_distance, occluded;
  std::vector<double> approach_jerk_median;  // episodes that moved in Approach (files before it: none)
  std::map<std::string, int> failures;
  void add(const nlohmann::json& r, bool feasible) {
    ++episodes;
    feasible_episodes += feasible;
    feasible_successes += feasible && r["success"].get<bool>();
    // Keys and types were checked (episodeRequiredKeys) when the file was read back.
    jerk_median.push_back(numberOrNan(r["tcp_jerk"]["median"]));
    static const nlohmann::json::json_pointer approach_jerk("/tcp_jerk_by_phase/approach/median");
    if (r.contains(approach_jerk))
      if (const double v = numberOrNan(r.at(approach_jerk)); std::isfinite(v)) approach_jerk_median.push_back(v);
    speed_median.push_back(numberOrNan(r["tcp_speed"]["median"]));
    min_distance.push_back(numberOrNan(r["min_hand_distance_m"]));
    occluded.push_back(numberOrNan(r["occluded_fraction"]));
    const nlohmann::json& contacts = r["robot_human_contacts"];  // a list (checked on reading)
    contact_episodes += !contacts.empty();
    for (const nlohmann::json& c : contacts)
      if (c.is_object() && c.contains("peak_force_n") && c["peak_force_n"].is_number())
        peak_force_n = std::max(peak_force_n, c["peak_force_n"].get<double>());
    if (r["success"].get<bool>()) {
      ++successes;
      // A HandoverSim success can end before the paper's total time is defined (null).
      if (const double a = numberOrNan(r["approach_time_s"]); std::isfinite(a)) approach.push_back(a);
      if (const double t = numberOrNan(r["total_time_s"]); std::isfinite(t)) total.push_back(t);
    } else {
      ++failures[!feasible ? "infeasible" : r["failure"].is_string() ? r["failure"].get<std::string>() : "unknown"];
    }
  }
};

std::string fmt(double v, int digits = 2) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

ConfigurationSample sample(const Config& c) {
  ConfigurationSample s;
  for (const auto& r : c.results) {
    ++s.episodes;
    if (!r["success"].get<bool>()) continue;
    ++s.successes;
    if (const double a = numberOrNan(r["approach_time_s"]); std::isfinite(a)) s.approach_s.push_back(a);
    if (const double t = numberOrNan(r["total_time_s"]); std::isfinite(t)) s.total_s.push_back(t);
  }
  return s;
}

std::string interval(const Interval& i, double scale = 1, int digits = 2) {
  if (std::isnan(i.low)) return "";
  return "[" + fmt(scale * i.low, digits) + ", " + fmt(scale * i.high, digits) + "]";
}

// Every other method against the baseline (yang2021) on the same configurations: the paired bootstrap's
// intervals of the differences, as summary.md's last table and comparison.csv.
void writeComparison(const SuiteOptions& o, const std::map<std::string, std::vector<ConfigurationSample>>& samples,
                     std::string& md) {
  const std::string reference = "yang2021";
  const auto ref = samples.find(reference);
  if (ref == samples.end() || samples.size() < 2) return;
  std::string csv = "method,reference,success_rate_diff,success_rate_diff_ci95_low,success_rate_diff_ci95_high,"
                    "approach_time_mean_diff_s,approach_time_mean_diff_ci95_low_s,approach_time_mean_diff_ci95_high_s,"
                    "total_time_mean_diff_s,total_time_mean_diff_ci95_low_s,total_time_mean_diff_ci95_high_s\n";
  md += "\n## Against " + reference + "\n\nDifferences (method - " + reference + ") with 95% intervals of a paired "
        "bootstrap over configurations (2000 resamples, each drawing the same configurations for both). An interval "
        "that holds 0 does not tell the two apart.\n\n| method | success (points) | approach time (s) | total time (s) |\n"
        "|---|---|---|---|\n";
  const SuiteFigures r = pooledFigures(ref->second);
  for (const std::string& name : o.methods) {
    const auto it = samples.find(name);
    if (name == reference || it == samples.end()) continue;
    const SuiteFigures m = pooledFigures(it->second);
    const SuiteIntervals d = bootstrapDifference(it->second, ref->second);
    csv += name + "," + reference + "," + fmt(m.success_rate - r.success_rate, 3) + "," + fmt(d.success_rate.low, 3) + "," +
           fmt(d.success_rate.high, 3) + "," + fmt(m.approach_mean_s - r.approach_mean_s) + "," + fmt(d.approach_mean_s.low) + "," +
           fmt(d.approach_mean_s.high) + "," + fmt(m.total_mean_s - r.total_mean_s) + "," + fmt(d.total_mean_s.low) + "," +
           fmt(d.total_mean_s.high) + "\n";
    md += "| " + name + " | " + fmt(100 * (m.success_rate - r.success_rate), 1) + " " + interval(d.success_rate, 100, 1) + " | " +
          fmt(m.approach_mean_s - r.approach_mean_s) + " " + interval(d.approach_mean_s) + " | " + fmt(m.total_mean_s - r.total_mean_s) + " " + interval(d.total_mean_s) + " |\n";
  }
  writeWhole(fs::path(o.out) / "comparison.csv", csv);
}

void writeSummaries(const SuiteOptions& o, const std::vector<Config>& configs, const EpisodeConfig& config) {
  std::map<std::string, Aggregate> by_method;
  std::map<std::string, std::vector<ConfigurationSample>> samples;  // per method, in scenario order
  std::string per_config = "scenario,method,trials,successes,success_rate,approach_time_mean_s,approach_time_std_s,"
                           "total_time_mean_s,total_time_std_s,jerk_median_mean,feasible\n";
  for (const Config& c : configs) {
    Aggregate a;
    for (const auto& r : c.results) a.add(r, c.feasible);
    samples[c.method].push_back(sample(c));
    Aggregate& m = by_method[c.method];
    ++m.configs;
    m.feasible_configs += c.feasible;
    for (const auto& r : c.results) m.add(r, c.feasible);
    per_config += c.scenario + "," + c.method + "," + std::to_string(a.episodes) + "," + std::to_string(a.successes) + "," +
                  fmt(a.episodes ? double(a.successes) / a.episodes : NAN, 3) + "," + fmt(mean(a.approach)) + "," +
                  fmt(stddev(a.approach)) + "," + fmt(mean(a.total)) + "," + fmt(stddev(a.total)) + "," +
                  fmt(mean(a.jerk_median)) + "," + (c.feasible ? "1" : "0") + "\n";
  }
  std::map<std::string, SuiteIntervals> intervals;
  std::string csv = "method,configurations,episodes,successes,success_rate,approach_time_mean_s,approach_time_std_s,"
                    "total_time_mean_s,total_time_std_s,tcp_speed_median_mean,tcp_jerk_median_mean,min_hand_distance_mean_m,"
                    "occluded_fraction_mean,failures,feasible_configurations,feasible_episodes,feasible_successes,"
                    "success_rate_feasible,human_contact_episodes,peak_contact_force_n,success_rate_ci95_low,success_rate_ci95_high,"
                    "approach_time_mean_ci95_low_s,approach_time_mean_ci95_high_s,total_time_mean_ci95_low_s,"
                    "total_time_mean_ci95_high_s,tcp_jerk_approach_median_mean\n";
  std::string md = "# " + o.suite + " suite\n\nUp to " + std::to_string(o.max_trials) + " trials per configuration, until " +
                   std::to_string(o.successes) + " successes. Times over successful episodes (mean +- std), from the "
                   "moment the human's hand reaches the handover pose; in brackets, 95% intervals of a bootstrap over "
                   "configurations (bootstrap.h). Feasible: the configurations where some grasp "
                   "has a clear IK solution at its standoff and on the line in (`handover feasibility`); failures on "
                   "the others count as infeasible.\n\n"
                   "| method | success | feasible: success | approach time (s) | total time (s) | TCP speed median (m/s) | jerk median (m/s^3) | "
                   "approach jerk median (m/s^3) | min hand distance (m) | occluded | human contacts (peak N) | failures |\n"
                   "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : o.methods) {
    const auto it = by_method.find(name);
    if (it == by_method.end()) continue;
    const Aggregate& a = it->second;
    std::string failures;
    for (const auto& [f, n] : a.failures) failures += (failures.empty() ? "" : " ") + f + ":" + std::to_string(n);
    const double rate = a.episodes ? double(a.successes) / a.episodes : NAN;
    const double feasible_rate = a.feasible_episodes ? double(a.feasible_successes) / a.feasible_episodes : NAN;
    const SuiteIntervals& ci = intervals[name] = bootstrapIntervals(samples[name]);
    csv += name + "," + std::to_string(a.configs) + "," + std::to_string(a.episodes) + "," + std::to_string(a.successes) + "," +
           fmt(rate, 3) + "," + fmt(mean(a.approach)) + "," + fmt(stddev(a.approach)) + "," + fmt(mean(a.total)) + "," +
           fmt(stddev(a.total)) + "," + fmt(mean(a.speed_median), 3) + "," + fmt(mean(a.jerk_median), 3) + "," +
           fmt(mean(a.min_distance), 3) + "," + fmt(mean(a.occluded), 3) + "," + failures + "," +
           std::to_string(a.feasible_configs) + "," + std::to_string(a.feasible_episodes) + "," +
           std::to_string(a.feasible_successes) + "," + fmt(feasible_rate, 3) + "," + std::to_string(a.contact_episodes) +
           "," + fmt(a.peak_force_n, 1) + "," + fmt(ci.success_rate.low, 3) + "," + fmt(ci.success_rate.high, 3) + "," +
           fmt(ci.approach_mean_s.low) + "," + fmt(ci.approach_mean_s.high) + "," + fmt(ci.total_mean_s.low) + "," +
           fmt(ci.total_mean_s.high) + "," + fmt(mean(a.approach_jerk_median), 3) + "\n";
    md += "| " + name + " | " + fmt(100 * rate, 1) + "% (" + std::to_string(a.successes) + "/" + std::to_string(a.episodes) +
          ") " + interval(ci.success_rate, 100, 1) + " | " + fmt(100 * feasible_rate, 1) + "% (" + std::to_string(a.feasible_successes) + "/" +
          std::to_string(a.feasible_episodes) + " in " + std::to_string(a.feasible_configs) + "/" + std::to_string(a.configs) +
          " configurations) | " + fmt(mean(a.approach)) + " +- " + fmt(stddev(a.approach)) + " " + interval(ci.approach_mean_s) +
          " | " + fmt(mean(a.total)) + " +- " + fmt(stddev(a.total)) + " " + interval(ci.total_mean_s) + " | " + fmt(mean(a.speed_median), 3) + " | " + fmt(mean(a.jerk_median), 3) + " | " +
          fmt(mean(a.approach_jerk_median), 3) + " | " + fmt(mean(a.min_distance), 3) + " | " + fmt(mean(a.occluded), 3) + " | " + std::to_string(a.contact_episodes) +
          (a.contact_episodes ? " (" + fmt(a.peak_force_n, 1) + ")" : "") + " | " + failures + " |\n";
  }
  writeComparison(o, samples, md);
  std::map<std::string, std::vector<const nlohmann::json*>> handoversim;
  for (const Config& c : configs)
    for (const auto& r : c.results)
      if (r["protocol"] == "handoversim") handoversim[c.method].push_back(&r);
  if (!handoversim.empty()) md += handoverSimSection(o.methods, handoversim, config.handoversim);
  writeWhole(fs::path(o.out) / "summary.csv", csv);
  writeWhole(fs::path(o.out) / "summary.md", md);
  writeWhole(fs::path(o.out) / "configurations.csv", per_config);
}

}  // namespace

std::string suiteNames() { return "location, rotation, household, smoke, perception"; }

std::vector<Scenario> loadSuiteScenarios(const std::string& suite, const std::string& scenes_dir) {
  std::vector<Scenario> scenarios;
  for (const std::string& f : suiteScenarios(suite, scenes_dir)) scenarios.push_back(loadScenario(f, scenes_dir));
  return scenarios;
}

std::vector<std::string> suiteScenarios(const std::string& suite, const std::string& scenes_dir) {
  std::string prefix;
  if (suite == "location") prefix = "location_";
  else if (suite == "rotation") prefix = "rotation_";
  else if (suite == "household") prefix = "household_";
  else if (suite == "perception") prefix = "";  // every shipped scenario
  else if (suite == "smoke")
    return {scenes_dir + "/scenarios/location_cracker_box_center_bottom.yaml",
            scenes_dir + "/scenarios/location_pepper_bottle_center_lying.yaml"};
  else
    throw InputError("--suite", suite, "unknown suite (known: " + suiteNames() + ")");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(scenes_dir + "/scenarios"))
    if (e.path().extension() == ".yaml" && e.path().filename().string().rfind(prefix, 0) == 0) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

SuiteReport runSuite(const SuiteOptions& options, const EpisodeConfig& config) {
  SuiteOptions o = options;
  if (o.methods.empty())
    for (const Method& m : allMethods())
      if (m.in_suites) o.methods.push_back(m.name);
  for (const std::string& m : o.methods) methodByName(m, "--methods");
  const std::string scenes = scenesDir();
  std::vector<Scenario> scenarios;
  std::vector<Config> configs;
  for (const std::string& path : suiteScenarios(o.suite, scenes)) {
    scenarios.push_back(loadScenario(path, scenes));
    scenarios.back().checkTimesWithin(effectiveTimeLimit(config));  // every scenario checked before any episode
    checkScenarioClearOfRobot(scenarios.back());
  }
  for (const Scenario& s : scenarios) {
    const bool feasible = scenarioFeasibility(s, config).feasible;
    for (const std::string& m : o.methods) configs.push_back({s.source, s.name, m, feasible, {}});
  }

  SuiteReport report;
  // Reuse finished episodes, in seed order, as far as they go; refuse a folder of another configuration
  // before any episode runs.
  const std::string fingerprint = configFingerprint(config);
  std::map<std::string, int> reused_versions;
  for (size_t i = 0; i < configs.size(); ++i) {
    Config& c = configs[i];
    const ResultIdentity identity{{{"/scenario", c.scenario}, {"/method", c.method},
                                   {"/motion", motionName(methodByName(c.method).motion)}}, fingerprint,
                                  fingerprintHex(scenarios[i / o.methods.size()].fingerprint)};
    for (int seed = 1; seed <= o.max_trials && c.successes() < o.successes; ++seed) {
      const fs::path p = episodePath(o.out, c, seed);
      if (!fs::exists(p)) break;
      ResultIdentity expected = identity;
      expected.fields.push_back({"/seed", seed});
      std::optional<nlohmann::json> stored = resumable(p, episodeRequiredKeys(), expected, o.out);
      if (!stored) {
        ++report.episodes_redone;
        break;
      }
      ++reused_versions[(*stored)["version"].get<std::string>()];
      c.results.push_back(std::move(*stored));
      ++report.episodes_reused;
    }
  }
  // Only the configuration is checked: say when reused episodes come from another build of the program.
  for (const auto& [version, n] : reused_versions)
    if (version != programVersion())
      std::fprintf(stderr, "resume: %d reused episodes were written by handover %s (this is %s)\n", n, version.c_str(),
                   programVersion());
  if (o.yardstick_step_s > 0) {
    std::vector<ConfigurationLeft> left;
    for (const Config& c : configs) {
      const int tried = static_cast<int>(c.results.size());
      const int at_most = c.successes() >= o.successes ? 0 : o.max_trials - tried;
      left.push_back({std::min(at_most, std::max(0, o.successes - c.successes())), at_most});
    }
    std::fprintf(stderr, "[%s] %s\n", o.suite.c_str(),
                 describe(estimateSuite(left, episodeCost(config.perception), o.jobs, o.yardstick_step_s), o.jobs,
                          o.yardstick_step_s).c_str());
  }

  std::mutex mutex;
  size_t next = 0;
  int done_episodes = 0, ok = 0, failed = 0;
  double busy_wall = 0;
  const auto start = Clock::now();
  auto finished = [&](const Config& c) { return c.successes() >= o.successes || static_cast<int>(c.results.size()) >= o.max_trials; };
  ProgressLine line;
  auto progress = [&] {
    int remaining_configs = 0;
    double trials_left = 0;
    for (const Config& c : configs)
      if (!finished(c)) {
        ++remaining_configs;
        // Expect about successes / rate more trials, within the cap.
        const int need = o.successes - c.successes();
        trials_left += std::min<double>(o.max_trials - c.results.size(), std::max(1, need));
      }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double per_episode = done_episodes ? busy_wall / done_episodes : 0;
    const double eta = per_episode * trials_left / std::max(1, o.jobs);
    char text[256];
    std::snprintf(text, sizeof text, "[%s] %d episodes run (%d ok, %d failed), %d configurations left, elapsed %s, ~%s left",
                  o.suite.c_str(), done_episodes, ok, failed, remaining_configs, minutes(elapsed).c_str(),
                  done_episodes ? minutes(eta).c_str() : "?");
    line.update(done_episodes / std::max(1.0, done_episodes + trials_left), text);
  };

  auto worker = [&] {
    for (;;) {
      size_t index;
      {
        std::lock_guard<std::mutex> lock(mutex);
        while (next < configs.size() && finished(configs[next])) ++next;
        if (next >= configs.size()) return;
        index = next++;
      }
      Config& c = configs[index];  // this worker owns it now
      const Scenario& scenario = scenarios[index / o.methods.size()];
      while (!finished(c)) {
        const int seed = static_cast<int>(c.results.size()) + 1;
        const EpisodeResult r = runEpisode(scenario, c.method, seed, config);
        const nlohmann::json j = toJson(r);
        writeWhole(episodePath(o.out, c, seed), j.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mutex);
        c.results.push_back(j);
        ++done_episodes;
        ++report.episodes_run;
        (r.success ? ok : failed) += 1;
        busy_wall += r.wall_time_s;
        report.wall_time_s += r.wall_time_s;
        report.sim_time_s += r.sim_time_s;
        if (o.progress) progress();
      }
    }
  };
  std::vector<std::thread> threads;
  std::vector<std::exception_ptr> errors(std::max(1, o.jobs));
  for (int i = 0; i < std::max(1, o.jobs); ++i)
    threads.emplace_back([&, i] {
      try {
        worker();
      } catch (...) {
        errors[i] = std::current_exception();
        std::lock_guard<std::mutex> lock(mutex);
        next = configs.size();  // the others stop after their current episode
      }
    });
  for (std::thread& t : threads) t.join();
  if (o.progress) line.finish();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  writeSummaries(o, configs, config);
  return report;
}

}  // namespace handover
