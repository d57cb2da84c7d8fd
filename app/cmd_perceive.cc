#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/frame_files.h"
#include "benchmarks/harness/episode_config.h"
#include "benchmarks/harness/grasp_trial.h"
#include "controller/kinematics/kinematic_chain.h"
#include "perception/io/image_io.h"
#include "perception/vision/vision_stack.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/ground_truth_masks.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/sensors/skeleton_tracker.h"

namespace handover::cli {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

nlohmann::json poseJson(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation();
  return {{"pos", {p.x(), p.y(), p.z()}}, {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace

int runPerceive(int argc, char** argv) {
  const Args args(argc, argv, 2, {"scenario", "out", "at", "width", "height", "config", "execute"});
  const bool execute = args.integer("execute", 0, 0, 1) == 1;
  const std::filesystem::path out = args.text("out");
  const Scenario scenario = loadScenario(args.text("scenario"), scenesDir());
  const EpisodeConfig config = args.has("config") ? loadEpisodeConfig(args.text("config")) : EpisodeConfig{};
  const int width = args.integer("width", config.camera_width, 16, 1280);
  const int height = args.integer("height", config.camera_height, 16, 720);
  const double at = args.has("at") ? args.number("at", 0, 600) : -1;
  makeOutputDir(out);

  // The scenario runs with the robot holding still at home until the hand reaches its handover pose.
  auto handover = HandoverWorld::create(scenario);
  World& world = handover->world();
  const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(scenesDir()));
  const KinematicChain chain = KinematicChain::fromUrdf(urdf);
  SimRobot robot(world, chain);
  robot.configure();
  robot.activate();
  const double until = at >= 0 ? at : handover->human().motion().handoverPoseTime();
  RobotState state;
  while (world.time() < until - 1e-9) {
    robot.read(state);
    robot.write(JointVelocities{});
    world.step();
  }
  robot.read(state);

  SceneConfig scene;  // the episode's camera
  RgbdCamera camera(world, scene.camera.name, width, height, RenderOptions{true, false});
  RgbdFrame frame;
  auto start = Clock::now();
  if (!camera.capture(frame)) throw std::runtime_error("rendering failed");
  const double render_ms = msSince(start);

  SkeletonTracker tracker(*handover, config.skeleton, scenario.seed);
  start = Clock::now();
  const HandObservation hand = tracker.observe(world.time(), &frame);
  const double tracking_ms = msSince(start);
  const auto joints = chain.jointNames();
  VisionStack vision(config.vision, urdf, std::vector<std::string>(joints.begin(), joints.end()));
  SegmentedFrame segmented;
  vision.segment(frame, state.q, robot.readOnce().width, hand, segmented);
  const std::vector<GraspCandidate> grasps = vision.grasps(segmented);
  const VisionTimings& ms = vision.lastTimings();
  const GroundTruthMasks truth = groundTruthMasks(world, frame);

  writeFrameFiles(frame, world, out);
  writeMaskPng(segmented.segmentation.hand_mask, width, height, (out / "hand_mask.png").string());
  writeMaskPng(segmented.segmentation.object_mask, width, height, (out / "object_mask.png").string());
  writePly(vision.lastCloud().object, (out / "object_cloud.ply").string());
  nlohmann::json grasp_list = nlohmann::json::array();
  int held = 0;
  bool top_held = false;
  std::vector<std::pair<double, bool>> outcomes;
  for (const GraspCandidate& g : grasps) {
    nlohmann::json j = {{"id", g.id}, {"pose", poseJson(g.T_base_grasp)}, {"score", g.score}, {"width_m", g.width}};
    if (execute) {
      // Each grasp executed on its own: the hand comes in, closes, the human lets go, lift and shake.
      const GraspTrialResult trial = runGraspTrial(scenario, g.T_base_grasp);
      j["held"] = trial.held;
      j["hand_contact"] = trial.hand_contact;
      held += trial.held;
      if (&g == &grasps.front()) top_held = trial.held;  // the tracker lists its best first
    }
    grasp_list.push_back(j);
  }
  std::ofstream((out / "grasps.json").string()) << nlohmann::json{{"frame", "base"}, {"grasps", grasp_list}}.dump(2) << "\n";
  const nlohmann::json report = {
      {"scenario", scenario.name},
      {"time_s", frame.time},
      {"hand_tracked", hand.tracked},
      {"tracking_error_m", hand.tracked ? (hand.p_base_hand - tracker.lastTruth()).norm() : -1.0},
      {"hand_pixels", segmented.segmentation.hand_pixels},
      {"object_pixels", segmented.segmentation.object_pixels},
      {"object_cloud_points", vision.lastCloud().object.size()},
      {"grasps", grasps.size()},
      {"iou_hand", maskIou(segmented.segmentation.hand_mask, truth.hand)},
      {"iou_object", maskIou(segmented.segmentation.object_mask, truth.object)},
      {"grasps_held", execute ? nlohmann::json(held) : nlohmann::json(nullptr)},
      {"top_grasp_held", execute && !grasps.empty() ? nlohmann::json(top_held) : nlohmann::json(nullptr)},
      {"ms", {{"render", render_ms}, {"body_tracking", tracking_ms}, {"segmentation", ms.segmentation},
              {"point_cloud", ms.cloud}, {"grasp_generation", ms.grasps}}}};
  std::ofstream((out / "perception.json").string()) << report.dump(2) << "\n";
  std::cout << report.dump() << "\n";
  return 0;
}

}  // namespace handover::cli
