#include "benchmarks/harness/episode_config.h"

namespace handover {

void fields(ConfigFields& f, ModuleRate& c) {
  f.field("rate_hz", c.rate_hz, 0.1, 1000);
  f.field("latency_s", c.latency_s, 0, 2);
}

void fields(ConfigFields& f, EpisodeConfig& c) {
  f.section("episode", [&c](ConfigFields& e) {
    e.field("time_limit_s", c.time_limit_s, 1, 600);
    e.field("no_grasp_s", c.no_grasp_s, 0.1, 600);
    section(e, "body_tracking", c.body_tracking);
    section(e, "grasp_generation", c.grasp_generation);
    e.field("tracker_noise", c.tracker_noise, 0, 0.1);
    e.field("place_hold_distance", c.place_hold_distance, 0.01, 1);
  });
  section(f, "oracle", c.oracle);
  fields(f, c.pipeline);
}

EpisodeConfig loadEpisodeConfig(const std::string& path) { return loadConfigFile<EpisodeConfig>(path); }

}  // namespace handover
