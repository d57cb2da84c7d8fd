#include "benchmarks/episode/episode_config.h"

namespace handover {
namespace {

void load(const YamlReader& r, ModuleRate& m) {
  r.read("rate_hz", m.rate_hz, 0.1, 1000);
  r.read("latency_s", m.latency_s, 0, 2);
  r.finish();
}

void load(const YamlReader& r, OracleGraspConfig& c) {
  r.read("position_noise", c.position_noise, 0, 0.1);
  r.read("rotation_noise", c.rotation_noise, 0, 1);
  r.read("hand_clearance", c.hand_clearance, 0, 0.2);
  r.read("table_clearance", c.table_clearance, 0, 0.2);
  r.read("min_outward_approach", c.min_outward_approach, -1, 1);
  r.finish();
}

}  // namespace

void load(const YamlReader& r, EpisodeConfig& c) {
  if (r.has("episode")) {
    const YamlReader e = r.child("episode");
    e.read("time_limit_s", c.time_limit_s, 1, 600);
    e.read("no_grasp_s", c.no_grasp_s, 0.1, 600);
    if (e.has("body_tracking")) load(e.child("body_tracking"), c.body_tracking);
    if (e.has("grasp_generation")) load(e.child("grasp_generation"), c.grasp_generation);
    e.read("hand_sphere_radius", c.hand_sphere_radius, 0, 0.3);
    e.read("tracker_noise", c.tracker_noise, 0, 0.1);
    e.read("place_hold_distance", c.place_hold_distance, 0.01, 1);
    e.finish();
  }
  if (r.has("mppi")) handover::load(r.child("mppi"), c.mppi);
  if (r.has("costs")) c.costs = std::make_shared<YamlReader>(r.child("costs"));
  if (r.has("task")) handover::load(r.child("task"), c.task);
  if (r.has("selection")) handover::load(r.child("selection"), c.selection);
  if (r.has("reactive")) handover::load(r.child("reactive"), c.reactive);
  if (r.has("oracle")) load(r.child("oracle"), c.oracle);
  r.finish();
}

EpisodeConfig loadEpisodeConfig(const std::string& path) {
  EpisodeConfig c;
  load(YamlReader::fromFile(path), c);
  return c;
}

}  // namespace handover
