#include <filesystem>
#include <iostream>
#include <optional>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_files.h"
#include "controller/common/write_file.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover::cli {
namespace {
struct RenderCommandOptions {
  std::string out, scenario, view;
  int width = 1280, height = 720;
  bool no_shadows = false;
};

int render(const RenderCommandOptions& o) {
  const std::filesystem::path out = o.out;
  SceneConfig config;
  config.camera.width = o.width;
  config.camera.height = o.height;
  const bool shadows = !o.no_shadows;
  if (!o.view.empty()) {  // a different viewpoint: camera position and the point it looks at
    const std::vector<double> v = parseNumbers("--view", o.view, 6);
    config.camera.position = {v[0], v[1], v[2]};
    config.camera.target = {v[3], v[4], v[5]};
    const Eigen::Vector3d forward = config.camera.target - config.camera.position;
    if (forward.norm() < 1e-3)
      throw UsageError("--view '" + o.view + "': the camera must not sit on the point it looks at");
    if (forward.normalized().cross(Eigen::Vector3d::UnitZ()).norm() < 1e-6)
      throw UsageError("--view '" + o.view + "': the camera must not look straight up or down (its image's up is +z)");
  }
  std::optional<Scenario> scenario;
  if (!o.scenario.empty()) scenario = loadScenario(o.scenario, scenesDir());
  makeOutputDir(out);  // every input checked, then the folder, before any work

  // With a scenario: the human holds the object at the handover pose; else the bare scene.
  std::unique_ptr<HandoverWorld> handover;
  std::unique_ptr<World> bare;
  if (scenario) {
    handover = HandoverWorld::create(*scenario, config);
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

  writeWholeSet(frameFiles(frame, geomNames(world), out));
  std::cout << "rendered " << frame.intrinsics.width << "x" << frame.intrinsics.height << " to " << out.string()
            << " (color.png, depth.png, segmentation.png, segmentation_ids.png, camera.json)\n";
  return 0;
}

}  // namespace

Command addRender(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* c = app.add_subcommand("render", "One frame of the robot's camera: color.png, depth.png (uint16 mm), "
                                             "segmentation.png, segmentation_ids.png, camera.json. With a scenario, the "
                                             "human holds its object at the handover pose.");
  c->add_option("--out", o->out, "folder for the files")->required();
  c->add_option("--scenario", o->scenario, "scenario file");
  c->add_option("--view", o->view, "camera position and the point it looks at: x,y,z,tx,ty,tz (m, base frame)");
  c->add_option("--width", o->width, "pixels")->capture_default_str()->check(CLI::Range(16, 4096));
  c->add_option("--height", o->height, "pixels")->capture_default_str()->check(CLI::Range(16, 4096));
  c->add_flag("--no-shadows", o->no_shadows, "render without shadows");
  return [o] { return render(*o); };
}

}  // namespace handover::cli
