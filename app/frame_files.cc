#include "app/frame_files.h"

#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "controller/common/write_file.h"
#include "perception/io/image_io.h"

namespace handover::cli {
namespace {

nlohmann::json cameraJson(const RgbdFrame& f, const std::vector<std::string>& names) {
  const CameraIntrinsics& K = f.intrinsics;
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) T.push_back({f.T_base_camera(r, 0), f.T_base_camera(r, 1), f.T_base_camera(r, 2), f.T_base_camera(r, 3)});
  nlohmann::json geoms = nlohmann::json::object();
  for (size_t i = 0; i < names.size(); ++i) geoms[std::to_string(i)] = names[i];
  return {{"intrinsics", {{"width", K.width}, {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy}}},
          {"T_base_camera", T},
          {"time_s", f.time},
          {"depth_png", "uint16 millimetres along the optical axis, 0 = no return"},
          {"segmentation_ids_png", "uint16 MuJoCo geom id + 1, 0 = background"},
          {"geom_names", geoms}};
}

}  // namespace

void makeOutputDir(const std::filesystem::path& dir) { checkWritableDir(dir); }

std::vector<std::string> geomNames(const World& world) {
  std::vector<std::string> names;
  const mjModel* m = world.model();
  for (int i = 0; i < m->ngeom; ++i) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, i);
    names.push_back(name ? name : "");
  }
  return names;
}

FileSet frameFiles(const RgbdFrame& frame, const std::vector<std::string>& geom_names, const std::filesystem::path& dir) {
  return {{dir / "color.png", colorPng(frame)},
          {dir / "depth.png", depthPng(frame)},
          {dir / "segmentation.png", segmentationPng(frame)},
          {dir / "segmentation_ids.png", segmentationIdsPng(frame)},
          {dir / "camera.json", cameraJson(frame, geom_names).dump(2) + "\n"}};
}

}  // namespace handover::cli
