#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_args.h"
#include "app/commands.h"
#include "controller/robot/control_loop.h"
#include "app/robot/dry_run_gripper.h"
#include "app/robot/robot_episode_json.h"
#include "app/robot/robot_session.h"
#include "benchmarks/harness/program_version.h"
#include "controller/collision/collision_model.h"
#include "controller/common/scenes_dir.h"
#include "controller/common/write_file.h"
#include "controller/pipeline/methods.h"
#include "controller/pipeline/speed_scale.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"
#include "perception/replay/frame_recording.h"
#ifdef HANDOVER_HAVE_FRANKA
#include "controller/robot/franka/franka_robot.h"
#endif

namespace handover::cli {
namespace {

struct RobotOptions {
  std::string backend = "mock", robot_ip, frames, method, out, config;
  int seed = 1;
  double speed_scale = 1.0;
  bool dry_run = false, realtime = false;
  double mock_object_width = -1;
};

// The backend's robot, gripper and control loop.
struct Backend {
  std::unique_ptr<RobotHardware> robot_owner;
  RobotHardware* robot = nullptr;
  Gripper* gripper = nullptr;
  std::unique_ptr<ControlLoop> loop;
  std::unique_ptr<Gripper> gripper_owner;
};

Backend makeBackend(const RobotOptions& o, const KinematicChain& chain) {
  Backend b;
  if (o.backend == "mock") {
    auto mock = std::make_unique<MockRobot>(chain, pandaHome());
    mock->setObjectWidth(o.mock_object_width);
    b.gripper = mock.get();
    b.loop = std::make_unique<MockControlLoop>(mock->period(), o.realtime);
    b.robot = mock.get();
    b.robot_owner = std::move(mock);
    return b;
  }
#ifdef HANDOVER_HAVE_FRANKA
  auto franka = std::make_unique<FrankaRobot>(o.robot_ip, chain);
  b.gripper_owner = std::make_unique<FrankaGripper>(o.robot_ip);
  b.gripper = b.gripper_owner.get();
  b.loop = std::make_unique<FrankaControlLoop>(*franka);
  b.robot = franka.get();
  b.robot_owner = std::move(franka);
  return b;
#else
  throw UsageError("--backend libfranka: this build has no libfranka backend (configure with libfranka installed, "
                   "e.g. -DCMAKE_PREFIX_PATH=/opt/libfranka; README \"On a real Panda\")");
#endif
}

}  // namespace

Command addRobot(CLI::App& app) {
  auto o = std::make_shared<RobotOptions>();
  CLI::App* c = app.add_subcommand(
      "robot", "The real-robot program: camera frames -> the vision stack -> the handover pipeline -> the robot "
               "(mock or libfranka); writes OUT/episode.json and OUT/robot.log. Exit 1 if no handover was done in the "
               "time limit, 3 if the watchdog or a refusal stopped the robot or it failed.");
  c->add_option("--backend", o->backend, "mock (the joints follow every command at once) or libfranka (a Panda)")
      ->capture_default_str()->check(CLI::IsMember({"mock", "libfranka"}));
  c->add_option("--robot-ip", o->robot_ip, "the Panda's address (libfranka)");
  c->add_option("--frames", o->frames, "recorded frames (`handover run --record-frames DIR`), played back on the robot's clock")->required();
  c->add_option("--method", o->method, "mpc, mpc-r, mpc-goalset, yang2021, yang2021-r, attractor or attractor-r")->required();
  c->add_option("--out", o->out, "folder for episode.json and robot.log")->required();
  c->add_option("--config", o->config, "configuration (YAML, as for `run`; `handover config` lists every key)");
  c->add_option("--seed", o->seed, "the MPC's sampling seed")->capture_default_str()->check(CLI::Range(0, 1 << 30));
  c->add_option("--speed-scale", o->speed_scale, "fraction of the robot's speed: velocity, acceleration and jerk limits and "
                                                 "task-space speed caps scaled as a motion slowed down by it")
      ->capture_default_str()->check(CLI::Range(1e-3, 1.0))->check(kFinite);
  c->add_flag("--dry-run", o->dry_run, "run everything, validate every command, send no motion (robot and gripper stay)");
  c->add_flag("--realtime", o->realtime, "mock: pace the loop by the wall clock, perception and MPC free-running "
                                         "(libfranka always is); default: lockstep, independent of the machine's speed");
  c->add_option("--mock-object-width", o->mock_object_width, "mock: the width (m) at which a grasp stops on the object; "
                                                             "negative: nothing between the fingers")
      ->capture_default_str()->check(kFinite);
  return [o] {
    if (o->backend == "libfranka" && o->robot_ip.empty()) throw UsageError("--backend libfranka needs --robot-ip");
    const Method& method = methodByName(o->method);
    EpisodeConfig config;
    if (!o->config.empty()) config = loadEpisodeConfig(o->config);
    const FrameRecording recording = FrameRecording::load(o->frames);
    checkWritableDir(o->out);

    const std::string scenes = scenesDir();
    const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(scenes));
    const KinematicChain full = KinematicChain::fromUrdf(urdf);
    const KinematicChain chain = full.withLimits(speedScaledLimits(full.limits(), o->speed_scale));
    const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
    const auto joint_names = chain.jointNames();
    VisionStack vision(config.vision, urdf, std::vector<std::string>(joint_names.begin(), joint_names.end()));
    ReplayFrameSource frames(recording);
    ReplayHandTracks hands(recording);

    Backend backend = makeBackend(*o, chain);
    RobotHardware& robot = *backend.robot;
    robot.setDryRun(o->dry_run);
    std::unique_ptr<DryRunGripper> dry_gripper;
    if (o->dry_run) dry_gripper = std::make_unique<DryRunGripper>(*backend.gripper);
    Gripper& gripper = dry_gripper ? *dry_gripper : *backend.gripper;
    if (robot.configure() != ReturnType::kOk || robot.activate() != ReturnType::kOk)
      throw std::runtime_error("the robot could not be started: " + robot.lastError());  // exit 3

    const bool real = o->backend == "libfranka";
    const bool wall_clock = o->realtime || real;
    // A real robot's velocity must stay continuous: a refusal repeats the last command and the session brakes.
    if (real) robot.setOnRefusal(RobotHardware::OnRefusal::kKeepLastCommand);
    PipelineScene scene;
    scene.table = recording.scene().table;
    scene.camera = recording.scene().camera;
    HandoverPipeline pipeline(speedScaledPipeline(config.pipeline, o->speed_scale), method, chain, collision, robot, gripper,
                              scene, static_cast<uint64_t>(o->seed),
                              wall_clock ? PlannerThreading::kThreaded : PlannerThreading::kThreadedLockstep);
    RobotSessionOptions options;
    options.lockstep = !wall_clock;
    options.wall_clock = wall_clock;
    options.time_limit_s = config.time_limit_s;
    options.full_speed_dq_max = full.limits().dq_max;
    options.stop_on_refusal = real;
    pipeline.reserveComputeTimes(static_cast<size_t>(options.time_limit_s / robot.period()) + 100);
    RobotSession session(config, pipeline, robot, gripper, frames, hands, vision, options);
    backend.loop->run([&session] { return session.step(); });
    session.finish();
    if (session.result().outcome == "running") session.fail("the control loop ended: " + robot.lastError());

    RobotRunInfo info;
    info.backend = o->backend;
    info.method = method.name;
    info.frames = o->frames;
    info.config_fingerprint = configFingerprint(config);
    info.version = programVersion();
    info.speed_scale = o->speed_scale;
    info.dry_run = o->dry_run;
    info.wall_clock = wall_clock;
    info.lockstep = options.lockstep;
    info.seed = static_cast<uint64_t>(o->seed);
    const std::filesystem::path out(o->out);
    std::string perception_error;
    if (session.perception().failed()) {
      try {
        std::rethrow_exception(session.perception().error());
      } catch (const std::exception& e) {
        perception_error = std::string("perception: ") + e.what() + "\n";
      }
    }
    writeWholeSet({{out / "episode.json", robotEpisodeJson(info, session, pipeline).dump(2) + "\n"},
                   {out / "robot.log", "recording: " + recording.source() + "\n" + session.log() + perception_error}});
    if (!perception_error.empty()) std::cerr << "handover robot: " << perception_error;
    const RobotSessionResult& r = session.result();
    std::cout << "robot " << o->backend << " " << method.name << ": " << r.outcome << (r.reason.empty() ? "" : " (" + r.reason + ")")
              << " after " << r.duration_s << " s, " << pipeline.task().graspAttempts() << " grasp attempts, "
              << r.rejected_commands << " refused commands, " << r.late_plan_steps << " late plans\n";
    if (r.outcome == "done") return 0;
    return r.outcome == "time_limit" ? 1 : 3;  // stopped by the watchdog or a refusal, or an error
  };
}

}  // namespace handover::cli
