#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_files.h"
#include "benchmarks/harness/perceive.h"
#include "benchmarks/harness/write_file.h"
#include "controller/common/scenes_dir.h"
#include "perception/io/image_io.h"

namespace handover::cli {
namespace {

nlohmann::json poseJson(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  return {{"pos", {p.x(), p.y(), p.z()}}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace

int runPerceive(int argc, char** argv) {
  const Args args(argc, argv, 2, {"scenario", "out", "at", "width", "height", "config", "execute"});
  const std::filesystem::path out = args.text("out");
  const Scenario scenario = loadScenario(args.text("scenario"), scenesDir());
  const EpisodeConfig config = args.has("config") ? loadEpisodeConfig(args.text("config")) : EpisodeConfig{};
  const int width = args.integer("width", config.camera_width, 16, 1280);
  const int height = args.integer("height", config.camera_height, 16, 720);
  const double at = args.has("at") ? args.number("at", 0, 600) : -1;
  const bool execute = args.integer("execute", 0, 0, 1) == 1;
  makeOutputDir(out);

  const PerceiveResult r = perceiveAt(scenario, config, width, height, at, execute);
  writeFrameFiles(r.frame, r.geom_names, out);
  const Segmentation& seg = r.segmented.segmentation;
  writeMaskPng(seg.hand_mask, width, height, (out / "hand_mask.png").string());
  writeMaskPng(seg.object_mask, width, height, (out / "object_mask.png").string());
  writePly(r.cloud.object, (out / "object_cloud.ply").string());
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
  writeWhole(out / "grasps.json", nlohmann::json{{"frame", "base"}, {"grasps", grasps}}.dump(2) + "\n");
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
  writeWhole(out / "perception.json", report.dump(2) + "\n");
  std::cout << report.dump() << "\n";
  return 0;
}

}  // namespace handover::cli
