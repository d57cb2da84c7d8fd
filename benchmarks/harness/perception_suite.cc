#include "benchmarks/harness/perception_suite.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "benchmarks/harness/episode_runner.h"
#include "benchmarks/harness/perceive.h"
#include "benchmarks/harness/program_version.h"
#include "benchmarks/harness/progress_line.h"
#include "benchmarks/harness/stored_result.h"
#include "benchmarks/harness/suite.h"
#include "controller/common/write_file.h"
#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"

namespace handover {
namespace {

namespace fs = std::filesystem;

double msPerCall(const EpisodeResult& r, const std::string& module) {
  for (const ModuleTiming& m : r.compute)
    if (m.module == module) return m.ms.mean;
  return 0;
}

// Milliseconds of compute per simulated second, per module.
nlohmann::json computePerSecond(const EpisodeResult& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const ModuleTiming& m : r.compute) j[m.module] = r.sim_time_s > 0 ? m.ms.count * m.ms.mean / r.sim_time_s : 0.0;
  return j;
}

nlohmann::json measureScenario(const Scenario& s, const PerceptionSuiteOptions& o, const EpisodeConfig& config) {
  EpisodeConfig vision = config, oracle = config;
  vision.perception = "vision";
  oracle.perception = "oracle";
  const PerceiveResult p = perceiveAt(s, vision, vision.camera_width, vision.camera_height, -1, true);
  int held = 0, contacts = 0;
  for (size_t i = 0; i < p.grasps.size(); ++i) held += p.held[i], contacts += p.hand_contact[i];
  EpisodeOptions measured;
  measured.measure_segmentation = true;
  const EpisodeResult m = runEpisode(s, o.method, 1, vision, measured);
  const EpisodeResult v = runEpisode(s, o.method, 1, vision);
  const EpisodeResult r = runEpisode(s, o.method, 1, oracle);
  const TrackingStats& t = m.tracking;
  return {
      {"scenario", s.name},
      {"config_fingerprint", configFingerprint(config)},
      {"scenario_fingerprint", fingerprintHex(s.fingerprint)},
      {"version", programVersion()},
      {"handover_pose", {{"hand_iou", p.hand_iou}, {"object_iou", p.object_iou}, {"tracked", p.hand.tracked},
                         {"tracking_error_m", p.tracking_error_m}, {"grasps", p.grasps.size()}, {"grasps_held", held},
                         {"grasps_touching_the_hand", contacts},
                         {"top_grasp_held", p.grasps.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.held.front() == 1)}}},
      {"episode", {{"method", o.method}, {"success", m.success}, {"failure", m.failure},
                   {"frames_waiting", m.segmentation.frames_waiting}, {"hand_iou_waiting", m.segmentation.hand_iou_waiting},
                   {"object_iou_waiting", m.segmentation.object_iou_waiting},
                   {"frames_approaching", m.segmentation.frames_approaching},
                   {"hand_iou_approaching", m.segmentation.hand_iou_approaching},
                   {"object_iou_approaching", m.segmentation.object_iou_approaching},
                   {"tracking_frames", t.frames}, {"occluded_frames", t.occluded_frames}, {"dropouts_occluded", t.dropouts_occluded},
                   {"clear_frames", t.clear_frames}, {"dropouts_clear", t.dropouts_clear},
                   {"tracking_error_mean_m", t.error_m.mean}, {"tracking_error_p95_m", t.error_m.p95}}},
      {"cost", {{"vision_wall_per_sim_s", v.wall_time_s / v.sim_time_s}, {"oracle_wall_per_sim_s", r.wall_time_s / r.sim_time_s},
                {"vision_over_oracle", (v.wall_time_s / v.sim_time_s) / (r.wall_time_s / r.sim_time_s)},
                {"vision_ms_per_call", {{"render", msPerCall(v, "render")}, {"body_tracking", msPerCall(v, "body_tracking")},
                                        {"segmentation", msPerCall(v, "segmentation")}, {"point_cloud", msPerCall(v, "point_cloud")},
                                        {"grasp_generation", msPerCall(v, "grasp_generation")}}},
                {"vision_ms_per_sim_s", computePerSecond(v)},
                {"oracle_ms_per_sim_s", computePerSecond(r)}}},
  };
}

// What writeSummary reads from a row.
const std::vector<RequiredKey>& rowRequiredKeys() {
  using T = JsonType;
  static const std::vector<RequiredKey> keys = {
      {"/handover_pose/hand_iou", T::number_or_null}, {"/handover_pose/object_iou", T::number_or_null},
      {"/handover_pose/grasps", T::integer}, {"/handover_pose/grasps_held", T::integer},
      {"/handover_pose/top_grasp_held", T::boolean_or_null},
      {"/episode/frames_approaching", T::integer}, {"/episode/hand_iou_approaching", T::number_or_null},
      {"/episode/object_iou_approaching", T::number_or_null}, {"/episode/tracking_error_mean_m", T::number_or_null},
      {"/episode/occluded_frames", T::integer}, {"/episode/dropouts_occluded", T::integer},
      {"/episode/clear_frames", T::integer}, {"/episode/dropouts_clear", T::integer},
      {"/cost/vision_over_oracle", T::number_or_null}, {"/version", T::string}};
  return keys;
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void writeSummary(const PerceptionSuiteOptions& o, const std::vector<nlohmann::json>& rows) {
  std::string md = "# perception suite\n\nThe vision stack on every shipped scenario: at the handover pose (robot at home) and in an "
                   "episode of `" + o.method + "` (seed 1). IoU against the renderer's masks; grasps executed in simulation "
                   "(the hand comes in, closes, the human lets go, lift and shake).\n\n"
                   "| scenario | IoU hand | IoU object | IoU hand, approach | IoU object, approach | grasps | held | top held | "
                   "tracking error (m) | dropouts occluded | dropouts clear | vision / oracle wall |\n"
                   "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv = "scenario,hand_iou,object_iou,hand_iou_approaching,object_iou_approaching,frames_approaching,grasps,grasps_held,"
                    "top_grasp_held,tracking_error_mean_m,occluded_frames,dropouts_occluded,clear_frames,dropouts_clear,vision_over_oracle\n";
  double hand = 0, object = 0, hand_a = 0, object_a = 0;
  int n_a = 0, grasps = 0, held = 0, top = 0, with_grasps = 0, occluded = 0, drop_occ = 0, clear = 0, drop_clear = 0;
  std::vector<double> ratios, errors;
  for (const nlohmann::json& r : rows) {
    const auto& h = r["handover_pose"];
    const auto& e = r["episode"];
    const auto& c = r["cost"];
    const bool approaching = e["frames_approaching"].get<int>() > 0;
    const std::string top_held = h["top_grasp_held"].is_null() ? "no grasp" : h["top_grasp_held"].get<bool>() ? "yes" : "no";
    md += "| " + r["scenario"].get<std::string>() + " | " + fmt(numberOrNan(h["hand_iou"])) + " | " + fmt(numberOrNan(h["object_iou"])) + " | " +
          (approaching ? fmt(numberOrNan(e["hand_iou_approaching"])) : "") + " | " + (approaching ? fmt(numberOrNan(e["object_iou_approaching"])) : "") + " | " +
          std::to_string(h["grasps"].get<int>()) + " | " + std::to_string(h["grasps_held"].get<int>()) + " | " + top_held + " | " +
          fmt(numberOrNan(e["tracking_error_mean_m"])) + " | " + std::to_string(e["dropouts_occluded"].get<int>()) + "/" +
          std::to_string(e["occluded_frames"].get<int>()) + " | " + std::to_string(e["dropouts_clear"].get<int>()) + "/" +
          std::to_string(e["clear_frames"].get<int>()) + " | " + fmt(numberOrNan(c["vision_over_oracle"]), 2) + " |\n";
    csv += r["scenario"].get<std::string>() + "," + fmt(numberOrNan(h["hand_iou"])) + "," + fmt(numberOrNan(h["object_iou"])) + "," +
           fmt(numberOrNan(e["hand_iou_approaching"])) + "," + fmt(numberOrNan(e["object_iou_approaching"])) + "," + std::to_string(e["frames_approaching"].get<int>()) +
           "," + std::to_string(h["grasps"].get<int>()) + "," + std::to_string(h["grasps_held"].get<int>()) + "," + top_held + "," +
           fmt(numberOrNan(e["tracking_error_mean_m"])) + "," + std::to_string(e["occluded_frames"].get<int>()) + "," +
           std::to_string(e["dropouts_occluded"].get<int>()) + "," + std::to_string(e["clear_frames"].get<int>()) + "," +
           std::to_string(e["dropouts_clear"].get<int>()) + "," + fmt(numberOrNan(c["vision_over_oracle"])) + "\n";
    hand += numberOrNan(h["hand_iou"]);
    object += numberOrNan(h["object_iou"]);
    if (approaching) {
      hand_a += numberOrNan(e["hand_iou_approaching"]);
      object_a += numberOrNan(e["object_iou_approaching"]);
      ++n_a;
    }
    grasps += h["grasps"].get<int>();
    held += h["grasps_held"].get<int>();
    if (!h["top_grasp_held"].is_null()) ++with_grasps, top += h["top_grasp_held"].get<bool>();
    occluded += e["occluded_frames"].get<int>(), drop_occ += e["dropouts_occluded"].get<int>();
    clear += e["clear_frames"].get<int>(), drop_clear += e["dropouts_clear"].get<int>();
    ratios.push_back(numberOrNan(c["vision_over_oracle"]));
    errors.push_back(numberOrNan(e["tracking_error_mean_m"]));
  }
  const double n = static_cast<double>(rows.size());
  md += "\n| over " + std::to_string(rows.size()) + " scenarios | value |\n|---|---|\n";
  md += "| IoU at the handover pose, hand / object (mean) | " + fmt(hand / n) + " / " + fmt(object / n) + " |\n";
  md += "| IoU while approaching, hand / object (mean over " + std::to_string(n_a) + " episodes) | " + fmt(hand_a / n_a) + " / " +
        fmt(object_a / n_a) + " |\n";
  md += "| grasps held (all generated) | " + std::to_string(held) + " / " + std::to_string(grasps) + " (" +
        fmt(100.0 * held / std::max(1, grasps), 1) + "%) |\n";
  md += "| top-scored grasp held | " + std::to_string(top) + " / " + std::to_string(rows.size()) + " scenarios (" +
        fmt(100.0 * top / n, 1) + "%); " + std::to_string(rows.size() - with_grasps) + " without grasps |\n";
  md += "| tracking dropouts, robot between camera and palm / not | " + fmt(100.0 * drop_occ / std::max(1, occluded), 1) + "% of " +
        std::to_string(occluded) + " frames / " + fmt(100.0 * drop_clear / std::max(1, clear), 1) + "% of " + std::to_string(clear) + " |\n";
  md += "| tracking error, palm (median of episode means) | " + fmt(median(errors)) + " m |\n";
  md += "| episode wall time, vision / oracle (median) | " + fmt(median(ratios), 2) + " |\n";
  writeWhole(fs::path(o.out) / "summary.md", md);
  writeWhole(fs::path(o.out) / "summary.csv", csv);
}

}  // namespace

PerceptionSuiteReport runPerceptionSuite(const PerceptionSuiteOptions& o, const EpisodeConfig& config) {
  const std::string scenes = scenesDir();
  const std::vector<Scenario> scenarios = loadSuiteScenarios("perception", scenes);
  std::vector<nlohmann::json> rows(scenarios.size());
  std::vector<bool> done(scenarios.size(), false);
  PerceptionSuiteReport report;
  const std::string fingerprint = configFingerprint(config);
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const fs::path p = fs::path(o.out) / "scenarios" / (scenarios[i].name + ".json");
    if (!fs::exists(p)) continue;
    const ResultIdentity expected{{{"/scenario", scenarios[i].name}, {"/episode/method", o.method}}, fingerprint,
                                  fingerprintHex(scenarios[i].fingerprint)};
    std::optional<nlohmann::json> stored = resumable(p, rowRequiredKeys(), expected, o.out);
    if (!stored) continue;
    rows[i] = std::move(*stored);
    done[i] = true;
    ++report.scenarios_reused;
  }
  std::mutex mutex;
  ProgressLine line;
  size_t next = 0;
  std::vector<std::exception_ptr> errors(std::max(1, o.jobs));
  auto worker = [&](int w) {
    try {
      for (;;) {
        size_t i;
        {
          std::lock_guard<std::mutex> lock(mutex);
          while (next < scenarios.size() && done[next]) ++next;
          if (next >= scenarios.size()) return;
          i = next++;
        }
        const nlohmann::json row = measureScenario(scenarios[i], o, config);
        writeWhole(fs::path(o.out) / "scenarios" / (scenarios[i].name + ".json"), row.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mutex);
        rows[i] = row;
        ++report.scenarios_run;
        if (o.progress) {
          const int n = report.scenarios_run + report.scenarios_reused;
          line.update(static_cast<double>(n) / scenarios.size(), "[perception] " + std::to_string(n) + " of " + std::to_string(scenarios.size()) + " scenarios");
        }
      }
    } catch (...) {
      errors[w] = std::current_exception();
      std::lock_guard<std::mutex> lock(mutex);
      next = scenarios.size();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, o.jobs); ++w) threads.emplace_back(worker, w);
  for (std::thread& t : threads) t.join();
  if (o.progress) line.finish();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  writeSummary(o, rows);
  return report;
}

}  // namespace handover
