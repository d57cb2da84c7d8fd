#include "benchmarks/harness/episode_json.h"

#include <cstdio>

namespace handover {
namespace {

nlohmann::json statsJson(const Stats& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}

nlohmann::json orNull(double v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Per phase: its statistics and sample count, or null for a phase the episode never moved in.
nlohmann::json jerkByPhase(const EpisodeResult& r) {
  nlohmann::json j = nlohmann::json::object();
  for (int p = 0; p < kMotionPhases; ++p) {
    const Stats& s = r.tcp_jerk_by_phase[p];
    nlohmann::json v = nullptr;
    if (s.count > 0) {
      v = statsJson(s);
      v["samples"] = s.count;
    }
    j[motionPhaseName(static_cast<MotionPhase>(p))] = v;
  }
  return j;
}

}  // namespace

nlohmann::json toJson(const EpisodeResult& r, bool timing) {
  nlohmann::json events = nlohmann::json::array();
  for (const HandoverEvent& e : r.events) events.push_back({{"time_s", e.time}, {"type", eventName(e.type)}, {"detail", e.detail}});
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactEpisode& c : r.contacts)
    contacts.push_back({{"start_s", c.start}, {"end_s", c.end}, {"robot_links", c.robot_bodies},
                        {"human_geoms", c.human_geoms}, {"peak_force_n", c.peak_force_n}});
  nlohmann::json j = {
      {"scenario", r.scenario},
      {"method", r.method},
      {"motion", r.motion},
      {"perception", r.perception},
      {"seed", r.seed},
      {"config_fingerprint", r.config_fingerprint},
      {"scenario_fingerprint", r.scenario_fingerprint},
      {"version", r.version},
      {"success", r.success},
      {"failure", r.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.failure)},
      {"approach_time_s", orNull(r.approach_time_s)},
      {"total_time_s", orNull(r.total_time_s)},
      {"protocol", r.protocol},
      {"execution_time_s", orNull(r.execution_time_s)},
      {"grasp_attempts", r.grasp_attempts},
      {"tcp_speed", statsJson(r.tcp_speed)},
      {"tcp_acc", statsJson(r.tcp_acc)},
      {"tcp_jerk", statsJson(r.tcp_jerk)},
      {"tcp_jerk_by_phase", jerkByPhase(r)},
      {"min_hand_distance_m", r.min_hand_distance_m},
      {"occluded_fraction", r.occluded_fraction},
      {"sim_time_s", r.sim_time_s},
      {"rejected_commands", r.rejected_commands},
      {"events", events},
      {"robot_human_contacts", contacts},
      {"tracking", {{"frames", r.tracking.frames}, {"occluded_frames", r.tracking.occluded_frames},
                    {"dropouts_occluded", r.tracking.dropouts_occluded}, {"clear_frames", r.tracking.clear_frames},
                    {"dropouts_clear", r.tracking.dropouts_clear}, {"error_m", statsJson(r.tracking.error_m)}}},
      {"task_log", r.task_log},
      {"segmentation", {{"frames_waiting", r.segmentation.frames_waiting}, {"hand_iou_waiting", r.segmentation.hand_iou_waiting},
                        {"object_iou_waiting", r.segmentation.object_iou_waiting},
                        {"frames_approaching", r.segmentation.frames_approaching},
                        {"hand_iou_approaching", r.segmentation.hand_iou_approaching},
                        {"object_iou_approaching", r.segmentation.object_iou_approaching}}},
  };
  if (timing) {
    nlohmann::json compute = nlohmann::json::object();
    for (const ModuleTiming& m : r.compute)
      compute[m.module] = {{"calls", m.ms.count}, {"mean_ms", m.ms.mean}, {"median_ms", m.ms.median}, {"max_ms", m.ms.max}};
    j["compute"] = compute;
    j["wall_time_s"] = r.wall_time_s;
    j["planning_time_s"] = r.planning_time_s;
    j["sim_seconds_per_wall_second"] = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  }
  return j;
}

const std::vector<RequiredKey>& episodeRequiredKeys() {
  static const std::vector<RequiredKey> keys = {
      {"/scenario", JsonType::string},          {"/method", JsonType::string},
      {"/seed", JsonType::integer},             {"/success", JsonType::boolean},
      {"/failure", JsonType::string_or_null},   {"/approach_time_s", JsonType::number_or_null},
      {"/total_time_s", JsonType::number_or_null}, {"/tcp_speed/median", JsonType::number_or_null},
      {"/tcp_jerk/median", JsonType::number_or_null}, {"/min_hand_distance_m", JsonType::number_or_null},
      {"/occluded_fraction", JsonType::number_or_null}, {"/sim_time_s", JsonType::number},
      {"/version", JsonType::string},           {"/robot_human_contacts", JsonType::array},
      {"/grasp_attempts", JsonType::integer},   {"/protocol", JsonType::string},
      {"/execution_time_s", JsonType::number_or_null},   {"/tcp_acc/median", JsonType::number_or_null}};
  return keys;
}

std::string summaryLine(const EpisodeResult& r) {
  char buf[256];
  if (r.success)
    std::snprintf(buf, sizeof(buf), "%s %s seed %llu: success, approach %.2f s, total %.2f s, %d attempt(s), jerk median %.2f m/s^3",
                  r.scenario.c_str(), r.method.c_str(), static_cast<unsigned long long>(r.seed), r.approach_time_s,
                  r.total_time_s, r.grasp_attempts, r.tcp_jerk.median);
  else
    std::snprintf(buf, sizeof(buf), "%s %s seed %llu: failure %s after %.2f s, %d attempt(s)", r.scenario.c_str(),
                  r.method.c_str(), static_cast<unsigned long long>(r.seed), r.failure.c_str(), r.sim_time_s,
                  r.grasp_attempts);
  return buf;
}

}  // namespace handover
