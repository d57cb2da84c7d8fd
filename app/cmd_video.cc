#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/episode_json.h"
#include "controller/common/write_file.h"
#include "controller/pipeline/methods.h"
#include "perception/io/side_by_side_video.h"
#include "sim/mjcf/scene_builder.h"

namespace handover::cli {

namespace {
struct VideoOptions {
  std::string scenario, methods, out, config, perception;
  int seed = 1, width = 640, height = 360;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

std::string outcome(const EpisodeResult& r) {
  char buf[96];
  if (r.success) std::snprintf(buf, sizeof buf, "success: approach %.2f s, total %.2f s", r.approach_time_s, r.total_time_s);
  else std::snprintf(buf, sizeof buf, "failure: %s at %.2f s", r.failure.c_str(), r.sim_time_s);
  return buf;
}
}  // namespace

Command addVideo(CLI::App& app) {
  auto o = std::make_shared<VideoOptions>();
  CLI::App* c = app.add_subcommand("video", "The same scenario and seed for each method, side by side from the viewer "
                                            "camera on one timeline: each panel labelled with the method, the task state, "
                                            "the time and (once its episode ended, holding its last frame) the outcome. H.264 MP4.");
  c->add_option("--scenario", o->scenario, "scenario file (scenes/scenarios/*.yaml)")->required();
  c->add_option("--methods", o->methods, "comma-separated methods, one panel each (e.g. mpc,yang2021)")->required();
  c->add_option("--out", o->out, "the video (.mp4)")->required();
  c->add_option("--seed", o->seed, "episode seed, the same for every method")->capture_default_str()->check(CLI::Range(0, 1 << 30));
  c->add_option("--perception", o->perception, "vision or oracle; default: the configuration's")->check(CLI::IsMember({"vision", "oracle"}));
  c->add_option("--config", o->config, "run configuration (YAML)");
  c->add_option("--width", o->width, "panel width (even)")->capture_default_str()->check(CLI::Range(64, 1920));
  c->add_option("--height", o->height, "panel height (even)")->capture_default_str()->check(CLI::Range(64, 1080));
  c->add_option("--jobs", o->jobs, "episodes at once")->capture_default_str()->check(CLI::Range(1, 256));
  return [o] {
    std::vector<std::string> methods;
    for (const std::string& m : parseNames("--methods", o->methods)) {
      const std::string name = methodByName(m, "--methods").name;
      if (std::find(methods.begin(), methods.end(), name) != methods.end()) throw UsageError("--methods '" + o->methods + "': " + name + " named twice");
      methods.push_back(name);
    }
    if (methods.size() > 9) throw UsageError("--methods: at most 9 panels");
    if (o->width % 2 || o->height % 2) throw UsageError("--width and --height must be even (H.264)");
    const std::filesystem::path out(o->out);
    if (out.extension() != ".mp4") throw UsageError("--out '" + o->out + "': expected a .mp4 file");
    const Scenario scenario = loadScenario(o->scenario, scenesDir());
    EpisodeConfig config;
    if (!o->config.empty()) config = loadEpisodeConfig(o->config);
    if (!o->perception.empty()) config.perception = o->perception;
    checkWritableDir(out.has_parent_path() ? out.parent_path() : std::filesystem::path("."));

    std::vector<Panel> panels(methods.size());
    std::vector<EpisodeResult> results(methods.size());
    std::vector<std::exception_ptr> errors(methods.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t i; (i = next++) < methods.size();) {
        try {
          EpisodeOptions options;
          options.video_width = o->width;
          options.video_height = o->height;
          Panel& panel = panels[i];
          options.frame_sink = [&panel](const RgbdFrame& f, double t, const char* state) {
            panel.frames.push_back(encodePanelFrame(f, t, state));
          };
          results[i] = runEpisode(scenario, methods[i], static_cast<uint64_t>(o->seed), config, options);
          panel.title = methods[i];
          panel.outcome = outcome(results[i]);
          panel.success = results[i].success;
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min<int>(o->jobs, methods.size()); ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
    for (const EpisodeResult& r : results) std::cout << summaryLine(r) << "\n";
    const int frames = writeSideBySide(panels, o->width, o->height, 30.0, o->out);
    std::cout << "video: " << o->out << ", " << methods.size() << " panels, " << frames << " frames ("
              << frames / 30.0 << " s at 30 fps)\n";
    return 0;
  };
}

}  // namespace handover::cli
