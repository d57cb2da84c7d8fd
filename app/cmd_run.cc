#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/episode_json.h"
#include "controller/common/write_file.h"
#include "controller/pipeline/methods.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

namespace {
struct RunOptions {
  std::string scenario, method, out, record, record_frames, config, perception, protocol, reachability, contact;
  int seed = 1;
};
}  // namespace

Command addRun(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* c = app.add_subcommand("run", "One handover episode; prints a summary line, writes OUT/episode.json with "
                                          "--out. Exit 1 if the handover failed.");
  c->add_option("--scenario", o->scenario, "scenario file (scenes/scenarios/*.yaml)")->required();
  c->add_option("--method", o->method, "mpc, mpc-r, mpc-goalset, yang2021, yang2021-r, attractor or attractor-r")->required();
  c->add_option("--seed", o->seed, "episode seed")->capture_default_str()->check(CLI::Range(0, 1 << 30));
  c->add_option("--out", o->out, "folder for episode.json");
  c->add_option("--record", o->record, "MP4 video of the episode from the viewer camera");
  c->add_option("--record-frames", o->record_frames, "folder for every camera frame the vision stack saw, with its time, "
                                                   "the robot's joints and the body tracker's outputs (replayed by `handover robot --frames`)");
  c->add_option("--config", o->config, "run configuration (YAML; `handover config` lists every key)");
  c->add_option("--perception", o->perception, "vision (the rendered camera) or oracle (simulator truth); default: "
                                               "the configuration's")
      ->check(CLI::IsMember({"vision", "oracle"}));
  c->add_option("--protocol", o->protocol, "paper (success once placed) or handoversim (HandoverSim's rules: success held near the goal, 13 s timeout); default: the configuration's")
      ->check(CLI::IsMember({"paper", "handoversim"}));
  c->add_option("--reachability", o->reachability, "the -R methods' reachability model: ik (solved per grasp) or learned (the shipped MLP); default: the configuration's")->check(CLI::IsMember({"ik", "learned"}));
  c->add_option("--contact", o->contact, "the Grasp state's contact detector: threshold (the wrist force) or learned (the shipped temporal conv net); default: the configuration's")->check(CLI::IsMember({"threshold", "learned"}));
  return [o] {
    const Scenario scenario = loadScenario(o->scenario, scenesDir());
    methodByName(o->method);  // fail before any work
    EpisodeConfig config;
    if (!o->config.empty()) config = loadEpisodeConfig(o->config);
    if (!o->perception.empty()) config.perception = o->perception;
    if (!o->protocol.empty()) config.protocol = o->protocol;
    if (!o->reachability.empty()) config.pipeline.selection.reachability = o->reachability;
    if (!o->contact.empty()) config.pipeline.contact.detector = o->contact;
    EpisodeOptions options;
    // Output folders are checked before the episode is simulated, not after.
    if (!o->record.empty()) {
      options.record_path = o->record;
      const std::filesystem::path p(options.record_path);
      checkWritableDir(p.has_parent_path() ? p.parent_path() : std::filesystem::path("."));
    }
    if (!o->out.empty()) checkWritableDir(o->out);
    if (!o->record_frames.empty()) {
      if (config.perception != "vision") throw UsageError("--record-frames needs --perception vision: the oracle has no camera");
      checkWritableDir(o->record_frames);
      options.record_frames_dir = o->record_frames;
    }
    const EpisodeResult result = runEpisode(scenario, o->method, static_cast<uint64_t>(o->seed), config, options);
    if (!o->out.empty()) writeWhole(std::filesystem::path(o->out) / "episode.json", toJson(result).dump(2) + "\n");
    std::cout << summaryLine(result) << "\n";
    return result.success ? 0 : 1;
  };
}

}  // namespace handover::cli
