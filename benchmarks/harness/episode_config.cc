#include "benchmarks/harness/episode_config.h"

#include "controller/common/fingerprint.h"
#include "controller/common/scenes_dir.h"
#include "controller/learned/learned_contact.h"
#include "controller/learned/learned_reachability.h"

namespace handover {

void fields(ConfigFields& f, ModuleRate& c) {
  f.field("rate_hz", c.rate_hz, 0.1, 1000);
  f.field("latency_s", c.latency_s, 0, 2);
}

void fields(ConfigFields& f, HandoverSimConfig& c) {
  f.field("time_limit_s", c.time_limit_s, 1, 600);
  f.field("goal_radius_m", c.goal_radius_m, 0.01, 1);
  f.field("goal_hold_s", c.goal_hold_s, 0, 5);
}

double effectiveTimeLimit(const EpisodeConfig& c) { return c.protocol == "handoversim" ? c.handoversim.time_limit_s : c.time_limit_s; }

void fields(ConfigFields& f, EpisodeConfig& c) {
  f.section("episode", [&c](ConfigFields& e) {
    e.field("protocol", c.protocol, {"paper", "handoversim"});
    section(e, "handoversim", c.handoversim);
    e.field("time_limit_s", c.time_limit_s, 1, 600);
    e.field("no_grasp_s", c.no_grasp_s, 0.1, 600);
    e.field("perception", c.perception, {"vision", "oracle"});
    section(e, "body_tracking", c.body_tracking);
    section(e, "segmentation", c.segmentation);
    section(e, "grasp_generation", c.grasp_generation);
    e.section("camera", [&c](ConfigFields& cam) {
      cam.field("width", c.camera_width, 16, 1280);
      cam.field("height", c.camera_height, 16, 720);
    });
    e.field("tracker_noise", c.tracker_noise, 0, 0.1);
    e.field("place_hold_distance", c.place_hold_distance, 0.01, 1);
  });
  section(f, "oracle", c.oracle);
  section(f, "feasibility", c.feasibility);
  section(f, "skeleton", c.skeleton);
  section(f, "vision", c.vision);
  fields(f, c.pipeline);
}

EpisodeConfig loadEpisodeConfig(const std::string& path) { return loadConfigFile<EpisodeConfig>(path); }

std::string configFingerprint(const EpisodeConfig& c) {
  std::uint64_t h = fnv1a(configToYamlText(c));
  // The learned model is part of what an episode was run with: a retrained one makes other episodes. Loading
  // it here also refuses a bad model file before any episode runs.
  if (c.pipeline.selection.reachability == "learned") {
    const std::string path = shippedReachabilityModel(scenesDir());
    LearnedReachability::load(path);
    h = fnv1a(YamlReader::readText(path), h);
  }
  if (c.pipeline.contact.detector == "learned") {
    const std::string path = shippedContactModel(scenesDir());
    LearnedContact::loadNet(path);
    h = fnv1a(YamlReader::readText(path), h);
  }
  return fingerprintHex(h);
}

}  // namespace handover
