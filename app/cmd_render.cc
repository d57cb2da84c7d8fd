#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "perception/io/image_io.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover::cli {
namespace {

nlohmann::json cameraJson(const RgbdFrame& f, const mjModel* m) {
  const CameraIntrinsics& K = f.intrinsics;
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) T.push_back({f.T_base_camera(r, 0), f.T_base_camera(r, 1), f.T_base_camera(r, 2), f.T_base_camera(r, 3)});
  nlohmann::json geoms = nlohmann::json::object();
  for (int i = 0; i < m->ngeom; ++i) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, i);
    geoms[std::to_string(i)] = name ? name : "";
  }
  return {{"intrinsics", {{"width", K.width}, {"height", K.height}, {"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy}}},
          {"T_base_camera", T},
          {"depth_png", "uint16 millimetres along the optical axis, 0 = no return"},
          {"segmentation_ids_png", "uint16 MuJoCo geom id + 1, 0 = background"},
          {"geom_names", geoms}};
}

}  // namespace

int runRender(int argc, char** argv) {
  const Args args(argc, argv, 2, {"out", "width", "height", "shadows", "scenario", "view"});
  const std::filesystem::path out = args.text("out");
  SceneConfig config;
  config.camera.width = args.integer("width", 1280, 16, 4096);
  config.camera.height = args.integer("height", 720, 16, 4096);
  const bool shadows = args.integer("shadows", 1, 0, 1) == 1;
  if (args.has("view")) {  // a different viewpoint: camera position and the point it looks at
    const std::vector<double> v = args.numbers("view", 6);
    config.camera.position = {v[0], v[1], v[2]};
    config.camera.target = {v[3], v[4], v[5]};
  }

  // With a scenario: the human holds the object at the handover pose; else the bare scene.
  std::unique_ptr<HandoverWorld> handover;
  std::unique_ptr<World> bare;
  if (args.has("scenario")) {
    handover = HandoverWorld::create(loadScenario(args.text("scenario"), scenesDir()), config);
  } else {
    bare = World::fromXml(buildSceneMjcf(config), "default scene");
  }
  World& world = handover ? handover->world() : *bare;
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  SimRobot robot(world, chain);
  if (handover) handover->human().placeAt(handover->human().motion().handoverPoseTime());
  RgbdCamera camera(world, config.camera.name, config.camera.width, config.camera.height, {true, shadows});
  RgbdFrame frame;
  if (!camera.capture(frame)) throw std::runtime_error("rendering failed");

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw UsageError("--out '" + out.string() + "': cannot create directory: " + ec.message());
  writeColorPng(frame, (out / "color.png").string());
  writeDepthPng(frame, (out / "depth.png").string());
  writeSegmentationPng(frame, (out / "segmentation.png").string());
  writeSegmentationIdsPng(frame, (out / "segmentation_ids.png").string());
  std::ofstream((out / "camera.json").string()) << cameraJson(frame, world.model()).dump(2) << "\n";
  std::cout << "rendered " << frame.intrinsics.width << "x" << frame.intrinsics.height << " to " << out.string()
            << " (color.png, depth.png, segmentation.png, segmentation_ids.png, camera.json)\n";
  return 0;
}

}  // namespace handover::cli
