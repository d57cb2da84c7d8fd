#include "benchmarks/harness/perceive.h"

#include <chrono>

#include "benchmarks/harness/grasp_trial.h"
#include "controller/common/scenes_dir.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/ground_truth_masks.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/sensors/skeleton_tracker.h"

namespace handover {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

PerceiveResult perceiveAt(const Scenario& scenario, const EpisodeConfig& config, int width, int height, double at, bool execute) {
  PerceiveResult r;
  auto handover = HandoverWorld::create(scenario);
  World& world = handover->world();
  const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(scenesDir()));
  const KinematicChain chain = KinematicChain::fromUrdf(urdf);
  SimRobot robot(world, chain);
  robot.configure();
  robot.activate();
  // The scenario runs with the robot holding still at home until the hand reaches its handover pose.
  const double until = at >= 0 ? at : handover->human().motion().handoverPoseTime();
  RobotState state;
  while (world.time() < until - 1e-9) {
    robot.read(state);
    robot.write(JointVelocities{});
    world.step();
  }
  robot.read(state);

  const SceneConfig scene;  // the episode's camera
  RgbdCamera camera(world, scene.camera.name, width, height, RenderOptions{true, false});
  auto start = Clock::now();
  camera.capture(r.frame);
  r.render_ms = msSince(start);  // with the segmentation pass the measurement needs
  const mjModel* m = world.model();
  for (int i = 0; i < m->ngeom; ++i) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, i);
    r.geom_names.push_back(name ? name : "");
  }

  SkeletonTracker tracker(*handover, config.skeleton, scenario.seed);
  start = Clock::now();
  r.hand = tracker.observe(world.time(), &r.frame);
  r.tracking_ms = msSince(start);
  if (r.hand.tracked) r.tracking_error_m = (r.hand.p_base_hand - tracker.lastTruth()).norm();
  const auto joints = chain.jointNames();
  VisionStack vision(config.vision, urdf, std::vector<std::string>(joints.begin(), joints.end()));
  vision.segment(r.frame, state.q, robot.readOnce().width, r.hand, r.segmented);
  r.grasps = vision.grasps(r.segmented);
  r.cloud = vision.lastCloud();
  r.cloud.hidden_hand = nullptr;  // it refers to the stack's own buffers
  r.ms = vision.lastTimings();
  const GroundTruthMasks truth = groundTruthMasks(world, r.frame);
  r.hand_iou = maskIou(r.segmented.segmentation.hand_mask, truth.hand);
  r.object_iou = maskIou(r.segmented.segmentation.object_mask, truth.object);
  if (execute)
    for (const GraspCandidate& g : r.grasps) {
      const GraspTrialResult trial = runGraspTrial(scenario, g.T_base_grasp);
      r.held.push_back(trial.held);
      r.hand_contact.push_back(trial.hand_contact);
    }
  return r;
}

}  // namespace handover
