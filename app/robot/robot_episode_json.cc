#include "app/robot/robot_episode_json.h"

#include "benchmarks/harness/stats.h"

namespace handover {
namespace {
nlohmann::json statsJson(const std::vector<double>& samples) {
  const Stats s = summarize(samples);
  return {{"count", s.count}, {"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}
}  // namespace

nlohmann::json robotEpisodeJson(const RobotRunInfo& info, const RobotSession& session, const HandoverPipeline& pipeline) {
  const RobotSessionResult& r = session.result();
  const TaskTimes& times = pipeline.task().times();
  nlohmann::json compute = nlohmann::json::object();
  for (const auto& [module, samples] : pipeline.computeTimes()) compute[module] = statsJson(samples);
  compute["segmentation"] = statsJson(session.perception().segmentationMs());
  compute["grasp_generation"] = statsJson(session.perception().graspMs());
  compute["loop_step"] = statsJson(session.stepMs());
  return {{"program", "handover robot"},
          {"backend", info.backend},
          {"method", info.method},
          {"frames", info.frames},
          {"seed", info.seed},
          {"speed_scale", info.speed_scale},
          {"dry_run", info.dry_run},
          {"wall_clock", info.wall_clock},
          {"lockstep", info.lockstep},
          {"config_fingerprint", info.config_fingerprint},
          {"version", info.version},
          {"outcome", r.outcome},
          {"reason", r.reason},
          {"duration_s", r.duration_s},
          {"grasp_attempts", pipeline.task().graspAttempts()},
          {"times", {{"approach_started", times.approach_started}, {"standoff_reached", times.standoff_reached},
                     {"closing_started", times.closing_started}, {"retreat_done", times.retreat_done},
                     {"placed", times.placed}, {"done", times.done}}},
          {"rejected_commands", r.rejected_commands},
          {"late_plan_steps", r.late_plan_steps},
          {"late_loop_periods", r.late_loop_periods},
          {"max_loop_gap_ms", r.max_loop_gap_ms},
          {"max_joint_travel_rad", r.max_joint_travel_rad},
          {"peak_joint_speed_fraction", r.peak_joint_speed_fraction},
          {"peak_tcp_speed", r.peak_tcp_speed},
          {"frames_segmented", r.frames_segmented},
          {"grasp_results", r.grasp_results},
          {"compute_ms", compute},
          {"task_log", pipeline.task().log()}};
}

}  // namespace handover
