#include <filesystem>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_files.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover::cli {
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

  makeOutputDir(out);
  writeFrameFiles(frame, geomNames(world), out);
  std::cout << "rendered " << frame.intrinsics.width << "x" << frame.intrinsics.height << " to " << out.string()
            << " (color.png, depth.png, segmentation.png, segmentation_ids.png, camera.json)\n";
  return 0;
}

}  // namespace handover::cli
