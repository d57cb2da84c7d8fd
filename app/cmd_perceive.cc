#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_files.h"
#include "benchmarks/harness/perceive.h"
#include "controller/common/write_file.h"
#include "controller/common/scenes_dir.h"
#include "perception/io/image_io.h"

namespace handover::cli {
namespace {

nlohmann::json poseJson(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  return {{"pos", {p.x(), p.y(), p.z()}}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

struct PerceiveOptions {
  std::string scenario, out, config;
  double at = -1;
  int width = 0, height = 0;  // 0: the configuration's camera
  bool execute = false;
};

int perceive(const PerceiveOptions& o) {
  const std::filesystem::path out = o.out;
  const Scenario scenario = loadScenario(o.scenario, scenesDir());
  const EpisodeConfig config = o.config.empty() ? EpisodeConfig{} : loadEpisodeConfig(o.config);
  makeOutputDir(out);  // every input checked, then the folder, before any work
  const int width = o.width ? o.width : config.camera_width;
  const int height = o.height ? o.height : config.camera_height;
  const double at = o.at;
  const bool execute = o.execute;

  const PerceiveResult r = perceiveAt(scenario, config, width, height, at, execute);
  FileSet files = frameFiles(r.frame, r.geom_names, out);
  const Segmentation& seg = r.segmented.segmentation;
  files.push_back({out / "hand_mask.png", maskPng(seg.hand_mask, width, height)});
  files.push_back({out / "object_mask.png", maskPng(seg.object_mask, width, height)});
  files.push_back({out / "object_cloud.ply", plyText(r.cloud.object)});
  nlohmann::json grasps = nlohmann::json::array();
  int held = 0;
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    const GraspCandidate& g = r.grasps[i];
    nlohmann::json j = {{"id", g.id}, {"pose", poseJson(g.T_base_grasp)}, {"score", g.score}, {"width_m", g.width}};
    if (execute) {
      j["held"] = r.held[i] == 1;
      j["hand_contact"] = r.hand_contact[i] == 1;
      held += r.held[i];
    }
    grasps.push_back(j);
  }
  files.push_back({out / "grasps.json", nlohmann::json{{"frame", "base"}, {"grasps", grasps}}.dump(2) + "\n"});
  const nlohmann::json report = {
      {"scenario", scenario.name},
      {"time_s", r.frame.time},
      {"hand_tracked", r.hand.tracked},
      {"tracking_error_m", r.tracking_error_m},
      {"hand_pixels", seg.hand_pixels},
      {"object_pixels", seg.object_pixels},
      {"object_cloud_points", r.cloud.object.size()},
      {"grasps", r.grasps.size()},
      {"iou_hand", r.hand_iou},
      {"iou_object", r.object_iou},
      {"grasps_held", execute ? nlohmann::json(held) : nlohmann::json(nullptr)},
      {"top_grasp_held", execute && !r.grasps.empty() ? nlohmann::json(r.held.front() == 1) : nlohmann::json(nullptr)},
      {"ms", {{"render_with_truth", r.render_ms}, {"body_tracking", r.tracking_ms}, {"segmentation", r.ms.segmentation},
              {"point_cloud", r.ms.cloud}, {"grasp_generation", r.ms.grasps}}}};
  files.push_back({out / "perception.json", report.dump(2) + "\n"});
  writeWholeSet(files);  // all of them or, on a failure, none changed
  std::cout << report.dump() << "\n";
  return 0;
}

}  // namespace

Command addPerceive(CLI::App& app) {
  auto o = std::make_shared<PerceiveOptions>();
  CLI::App* c = app.add_subcommand("perceive", "The vision stack once, on the frame at the handover pose (or --at): "
                                               "masks, object cloud, grasps, per-stage ms, IoU against the renderer.");
  c->add_option("--scenario", o->scenario, "scenario file")->required();
  c->add_option("--out", o->out, "folder for the files")->required();
  c->add_option("--at", o->at, "scenario time of the frame, s (default: when the hand reaches the handover pose)")
      ->check(kFinite & CLI::Range(0.0, 600.0));
  c->add_option("--width", o->width, "pixels (default: the configuration's camera, 640)")->check(CLI::Range(16, 1280));
  c->add_option("--height", o->height, "pixels (default: the configuration's camera, 360)")->check(CLI::Range(16, 720));
  c->add_option("--config", o->config, "run configuration (YAML)");
  c->add_flag("--execute", o->execute, "also try every grasp in simulation (held, hand contact)");
  return [o] { return perceive(*o); };
}

}  // namespace handover::cli
