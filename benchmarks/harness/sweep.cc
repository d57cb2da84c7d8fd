#include "benchmarks/harness/sweep.h"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "benchmarks/harness/episode_json.h"
#include "benchmarks/harness/progress_line.h"
#include "benchmarks/harness/stored_result.h"
#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "controller/pipeline/methods.h"
#include "sim/scenario/scenario.h"

namespace handover {
namespace {

namespace fs = std::filesystem;

struct Task {
  size_t point, scenario;
  std::string method;
  int seed;
};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const nlohmann::json& j) {
  const double v = numberOrNan(j);
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string row(const SweepSpec& spec, const Task& t, const std::string& fingerprint, const nlohmann::json& e) {
  std::string r = std::to_string(t.point) + "," + fingerprint;
  for (const std::string& v : spec.points[t.point].values) r += "," + csvField(v);
  const bool success = e["success"].get<bool>();
  r += "," + e["scenario"].get<std::string>() + "," + t.method + "," + std::to_string(t.seed) + "," + (success ? "1" : "0") + "," +
       (e["failure"].is_string() ? e["failure"].get<std::string>() : "") + "," +
       (success ? number(e["approach_time_s"]) : "") + "," + (success ? number(e["total_time_s"]) : "") + "," +
       std::to_string(e["grasp_attempts"].get<int>()) + "," + number(e["tcp_speed"]["median"]) + "," +
       number(e["tcp_acc"]["median"]) + "," + number(e["tcp_jerk"]["median"]) + "," + number(e["min_hand_distance_m"]) + "," +
       number(e["occluded_fraction"]) + "," + std::to_string(e["robot_human_contacts"].size()) + "," + number(e["sim_time_s"]) + "\n";
  return r;
}

std::string header(const SweepSpec& spec) {
  std::string h = "point,config_fingerprint";
  for (const std::string& k : spec.grid_keys) h += "," + csvField(k);
  return h + ",scenario,method,seed,success,failure,approach_time_s,total_time_s,grasp_attempts,tcp_speed_median,"
             "tcp_acc_median,tcp_jerk_median,min_hand_distance_m,occluded_fraction,human_contacts,sim_time_s\n";
}

}  // namespace

void parseShard(const std::string& text, int& index, int& count) {
  const size_t slash = text.find('/');
  try {
    size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("--shard", text, "expected I/N, e.g. 2/8");
  }
  if (count < 1 || index < 1 || index > count) throw InputError("--shard", text, "expected 1 <= I <= N in I/N");
}

void checkSweepDistinct(const SweepSpec& spec) {
  // Episodes are filed by scenario name and configuration: two of either would be one episode run twice.
  std::vector<std::string> names;
  for (const std::string& f : spec.scenario_files) {
    const std::string name = std::filesystem::path(f).stem().string();
    for (size_t j = 0; j < names.size(); ++j)
      if (names[j] == name)
        throw InputError(spec.path, "scenarios", "two scenarios named '" + name + "': " + spec.scenario_files[j] + " and " + f);
    names.push_back(name);
  }
  std::vector<std::string> fingerprints;
  for (size_t i = 0; i < spec.points.size(); ++i) {
    fingerprints.push_back(configFingerprint(spec.points[i].config));
    for (size_t j = 0; j < i; ++j)
      if (fingerprints[j] == fingerprints[i])
        throw InputError(spec.path, "grid", "grid points " + std::to_string(j) + " and " + std::to_string(i) +
                                                " are the same configuration (a value repeated, or one the command line overrides)");
  }
}

SweepReport runSweep(const SweepSpec& spec, const SweepOptions& o) {
  const std::string scenes = scenesDir();
  std::vector<Scenario> scenarios;
  for (const std::string& f : spec.scenario_files) {
    scenarios.push_back(loadScenario(f, scenes));
    for (const GridPoint& p : spec.points) scenarios.back().checkTimesWithin(effectiveTimeLimit(p.config));
    checkScenarioClearOfRobot(scenarios.back());
  }
  checkSweepDistinct(spec);
  std::vector<std::string> fingerprints;
  for (const GridPoint& p : spec.points) fingerprints.push_back(configFingerprint(p.config));

  // The sweep's rows in order; this shard's share of them.
  std::vector<Task> tasks;
  size_t k = 0;
  for (size_t p = 0; p < spec.points.size(); ++p)
    for (size_t s = 0; s < scenarios.size(); ++s)
      for (const std::string& m : spec.methods)
        for (int seed : spec.seeds) {
          if (k++ % o.shard_count == static_cast<size_t>(o.shard_index - 1)) tasks.push_back({p, s, m, seed});
        }
  auto path = [&](const Task& t) {
    return fs::path(o.out) / "points" / fingerprints[t.point] / "episodes" / scenarios[t.scenario].name / t.method /
           ("seed_" + std::to_string(t.seed) + ".json");
  };
  auto identity = [&](const Task& t) {
    return ResultIdentity{{{"/scenario", scenarios[t.scenario].name}, {"/method", t.method},
                           {"/motion", motionName(methodByName(t.method).motion)}, {"/seed", t.seed}},
                          fingerprints[t.point], fingerprintHex(scenarios[t.scenario].fingerprint)};
  };

  SweepReport report;
  report.episodes = static_cast<int>(tasks.size());
  std::vector<std::optional<nlohmann::json>> results(tasks.size());
  std::vector<size_t> pending;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const fs::path p = path(tasks[i]);
    if (fs::exists(p)) results[i] = resumable(p, episodeRequiredKeys(), identity(tasks[i]), o.out);
    if (results[i]) ++report.reused;
    else pending.push_back(i);
  }
  if (o.dry_run) return report;
  if (o.merge && !pending.empty())
    throw InputError(o.out, path(tasks[pending.front()]).string(),
                     "missing: " + std::to_string(pending.size()) + " of the sweep's " + std::to_string(tasks.size()) +
                         " episodes are not there yet (run the shards first)");

  std::mutex mutex;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  int done = 0;
  ProgressLine line;
  std::vector<std::exception_ptr> errors(std::max(1, o.jobs));
  auto worker = [&](int w) {
    try {
      for (size_t n; !stop && (n = next++) < pending.size();) {
        const Task& t = tasks[pending[n]];
        const EpisodeResult r = runEpisode(scenarios[t.scenario], t.method, t.seed, spec.points[t.point].config);
        nlohmann::json j = toJson(r);
        writeWhole(path(t), j.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mutex);
        results[pending[n]] = std::move(j);
        ++done;
        if (o.progress)
          line.update(double(done) / pending.size(), "[sweep] " + std::to_string(done) + " of " + std::to_string(pending.size()) +
                                                      " episodes run (" + std::to_string(report.reused) + " reused)");
      }
    } catch (...) {
      errors[w] = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, o.jobs); ++w) threads.emplace_back(worker, w);
  for (std::thread& t : threads) t.join();
  if (o.progress && !pending.empty()) line.finish();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  report.run = done;

  std::string csv = header(spec);
  for (size_t i = 0; i < tasks.size(); ++i) csv += row(spec, tasks[i], fingerprints[tasks[i].point], *results[i]);
  const bool whole = o.shard_count == 1;
  report.csv_path = (fs::path(o.out) / (whole ? std::string("sweep.csv")
                                              : "sweep.shard-" + std::to_string(o.shard_index) + "-of-" +
                                                    std::to_string(o.shard_count) + ".csv")).string();
  writeWhole(report.csv_path, csv);
  return report;
}

}  // namespace handover
