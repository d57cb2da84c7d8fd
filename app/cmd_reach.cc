#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_args.h"
#include "app/commands.h"
#include "controller/common/write_file.h"
#include "benchmarks/harness/episode_config.h"
#include "perception/io/video_writer.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/motion/line_proposal.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/sim_robot.h"

namespace handover::cli {
namespace {

constexpr double kReachFromShoulder = 1.1;  // m: the Panda with its hand reaches about 1.07 m

Pose parseTarget(const std::vector<double>& v) {
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (q.norm() < 1e-6) throw UsageError("--target: the quaternion (qw, qx, qy, qz) must not be zero");
  const Eigen::Vector3d p(v[0], v[1], v[2]);
  if ((p - Eigen::Vector3d(0, 0, 0.333)).norm() > kReachFromShoulder)
    throw UsageError("--target: position is beyond the Panda's reach (more than 1.1 m from its shoulder)");
  if (p.z() < 0.0) throw UsageError("--target: position is below the table top (z < 0)");
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = p;
  return T;
}


struct ReachOptions {
  std::string target, record, config;
  double timeout = 10;
};

int reach(const ReachOptions& o) {
  const Pose target = parseTarget(parseNumbers("--target", o.target, 7));
  const double timeout = o.timeout;

  // The run configuration's MPC sections (mppi, costs, proposal); the others are read and checked too.
  const PipelineConfig config = o.config.empty() ? PipelineConfig{} : loadEpisodeConfig(o.config).pipeline;

  SceneConfig scene;
  scene.camera.width = 640;
  scene.camera.height = 360;
  auto world = World::fromXml(buildSceneMjcf(scene), "default scene");
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenesDir()), chain);
  Mppi mppi(chain, collision, config.mppi, config.costs);
  SimRobot robot(*world, chain);
  robot.configure();
  robot.activate();
  MpcController controller(mppi, chain.limits(), robot.period());
  controller.setProposer(lineProposer(chain, mppi.config().dt, config.proposal));

  std::unique_ptr<RgbdCamera> camera;
  std::unique_ptr<VideoWriter> video;
  RgbdFrame frame;
  constexpr double kFps = 30;
  if (!o.record.empty()) {
    const std::filesystem::path path = o.record;
    checkWritableDir(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
    RenderOptions options;
    options.segmentation = false;
    camera = std::make_unique<RgbdCamera>(*world, scene.camera.name, scene.camera.width, scene.camera.height, options);
    video = std::make_unique<VideoWriter>(path.string(), scene.camera.width, scene.camera.height, kFps);
  }

  MpcGoals goals;
  goals.tcp_goals = {target};
  goals.table = boxObstacleFromGeom(*world, "table_top");
  RobotState s;
  robot.read(s);
  controller.reset(s);
  double pos_err = 0, rot_err = 0, reached_at = -1;
  const int frame_every = static_cast<int>(std::lround(1.0 / (kFps * robot.period())));
  for (int k = 0; k * robot.period() < timeout; ++k) {
    robot.read(s);
    const Pose T = robot.tcpPoseTruth();
    pos_err = (T.translation() - target.translation()).norm();
    rot_err = Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle();
    if (video && k % frame_every == 0 && camera->capture(frame)) video->write(frame);
    if (pos_err < 0.01 && rot_err < 5 * M_PI / 180) {
      reached_at = s.time;
      break;
    }
    if (robot.write(controller.update(goals)) != ReturnType::kOk)
      throw std::runtime_error("the robot refused a command: " + robot.lastError());
    world->step();
  }
  if (video) video->finish();
  std::printf("{\"reached\": %s, \"time_s\": %.3f, \"position_error_m\": %.4f, \"angle_error_deg\": %.2f, \"mpc_iterations\": %d}\n",
              reached_at >= 0 ? "true" : "false", reached_at >= 0 ? reached_at : s.time, pos_err, rot_err * 180 / M_PI,
              controller.iterations());
  return reached_at >= 0 ? 0 : 1;
}

}  // namespace

Command addReach(CLI::App& app) {
  auto o = std::make_shared<ReachOptions>();
  CLI::App* c = app.add_subcommand("reach", "The MPC drives the simulated Panda from home to a TCP pose (JSON result). "
                                            "Exit 1 if not reached before the timeout.");
  c->add_option("--target", o->target, "TCP pose in the base frame: x,y,z,qw,qx,qy,qz (m, unit quaternion)")->required();
  c->add_option("--record", o->record, "MP4 video from the robot's camera");
  c->add_option("--timeout", o->timeout, "s")->capture_default_str()->check(kFinite & CLI::Range(0.1, 600.0));
  c->add_option("--config", o->config, "run configuration (YAML): its mppi, costs and proposal sections");
  return [o] { return reach(*o); };
}

}  // namespace handover::cli
