#include "benchmarks/harness/episode_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <map>
#include <optional>
#include <memory>

#include "benchmarks/harness/episode_perception.h"
#include "benchmarks/harness/motion_metrics.h"
#include "benchmarks/harness/program_version.h"
#include "controller/collision/collision_model.h"
#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "controller/common/scoped_timer.h"
#include "controller/geometry/primitive_distance.h"
#include "controller/pipeline/handover_pipeline.h"
#include "benchmarks/harness/handoversim_success.h"
#include "perception/io/video_writer.h"
#include "sim/mjcf/mjcf_xml.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/scenario/approach_clearance.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

using Clock = std::chrono::steady_clock;

// Independent streams for the modules, all from the episode seed and the scenario's seed.
uint64_t streamSeed(uint64_t seed, uint64_t scenario_seed, uint64_t stream) {
  uint64_t x = seed * 0x9E3779B97F4A7C15ull ^ (scenario_seed + 0x632BE59BD9B4E019ull) * (stream + 1);
  x ^= x >> 31;
  return x * 0xBF58476D1CE4E5B9ull;
}

long ticksOf(double seconds, double period) { return std::lround(seconds / period); }

// Body tracking against the truth, and its dropouts while the robot is or is not between the camera and
// the palm (tracking ticks, all sorted).
TrackingStats trackingStats(const std::vector<TrackingSample>& samples, const std::vector<long>& occluded_ticks) {
  TrackingStats t;
  std::vector<double> errors;
  for (const TrackingSample& s : samples) {
    const bool occluded = std::binary_search(occluded_ticks.begin(), occluded_ticks.end(), s.tick);
    ++(occluded ? t.occluded_frames : t.clear_frames);
    if (!s.tracked) ++(occluded ? t.dropouts_occluded : t.dropouts_clear);
    else errors.push_back(s.error_m);
  }
  t.frames = static_cast<int>(samples.size());
  t.error_m = summarize(errors);
  return t;
}

SegmentationStats segmentationStats(const std::vector<SegmentationSample>& samples, const std::vector<long>& approach_ticks) {
  SegmentationStats s;
  for (const SegmentationSample& m : samples) {
    const bool approaching = std::binary_search(approach_ticks.begin(), approach_ticks.end(), m.tick);
    (approaching ? s.hand_iou_approaching : s.hand_iou_waiting) += m.hand_iou;
    (approaching ? s.object_iou_approaching : s.object_iou_waiting) += m.object_iou;
    ++(approaching ? s.frames_approaching : s.frames_waiting);
  }
  if (s.frames_waiting) s.hand_iou_waiting /= s.frames_waiting, s.object_iou_waiting /= s.frames_waiting;
  if (s.frames_approaching) s.hand_iou_approaching /= s.frames_approaching, s.object_iou_approaching /= s.frames_approaching;
  return s;
}

std::string viewerCameraMjcf() {
  const Eigen::Vector3d eye(0.95, -0.80, 0.70), target(0.50, 0.0, 0.30);
  return "<mujoco><worldbody><camera name='viewer' pos='" + mjcf::vec(eye) + "' xyaxes='" + lookAtXyAxes(eye, target) +
         "' fovy='55'/></worldbody></mujoco>";
}

// The robot's collision spheres at home, base frame, with their links' names.
void checkClearOfRobotAtHome(const Scenario& scenario, const KinematicChain& chain, const CollisionModel& collision) {
  std::vector<Pose> frames;
  chain.forward(pandaHome(), frames);
  std::vector<Eigen::Vector4d> spheres;
  collision.place(frames, spheres);
  std::vector<std::string> links(spheres.size());
  for (const CollisionModel::Link& link : collision.links)
    for (int s = link.first; s < link.first + link.count; ++s) links[s] = link.name;
  checkApproachClear(scenario, spheres, links);
}

MotionPhase motionPhase(TaskState s) {
  switch (s) {
    case TaskState::kWait:
    case TaskState::kApproach: return MotionPhase::kApproach;
    case TaskState::kGraspForward:
    case TaskState::kGraspClose:
    case TaskState::kGraspRetreat: return MotionPhase::kGrasp;
    default: return MotionPhase::kDrop;
  }
}

}  // namespace

void checkScenarioClearOfRobot(const Scenario& scenario) {
  const std::string scenes = scenesDir();
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  checkClearOfRobotAtHome(scenario, chain, CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain));
}

EpisodeResult runEpisode(const Scenario& scenario, const std::string& method_name, uint64_t seed,
                         const EpisodeConfig& config, const EpisodeOptions& options) {
  const auto wall_start = Clock::now();
  const Method& method = methodByName(method_name);
  scenario.checkTimesWithin(effectiveTimeLimit(config));
  const std::string scenes = scenesDir();

  SceneConfig scene;
  const bool filmed = !options.record_path.empty() || options.frame_sink;
  if (filmed) scene.extra_mjcf.push_back(viewerCameraMjcf());
  auto handover = HandoverWorld::create(scenario, scene);
  World& world = handover->world();
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
  checkClearOfRobotAtHome(scenario, chain, collision);
  SimRobot robot(world, chain);
  robot.configure();
  robot.activate();
  const double dt = robot.period();

  std::optional<FrameRecorder> recorder;
  if (!options.record_frames_dir.empty()) {
    if (config.perception != "vision")
      throw InputError("--record-frames", "perception", "frames are recorded only with perception vision (the oracle has no camera)");
    recorder.emplace(options.record_frames_dir);
  }
  const std::unique_ptr<EpisodePerception> perception = makeEpisodePerception(
      config, *handover, robot, scene.camera.name, streamSeed(seed, scenario.seed, 2), streamSeed(seed, scenario.seed, 1),
      options.measure_segmentation, recorder ? &*recorder : nullptr);

  PipelineScene known;
  known.table = boxObstacleFromGeom(world, "table_top");
  known.camera = scene.camera.position;
  HandoverPipeline pipeline(config.pipeline, method, chain, collision, robot, robot, known,
                            streamSeed(seed, scenario.seed, 3) % 1000000007ull);
  const TaskStateMachine& task = pipeline.task();

  std::unique_ptr<RgbdCamera> camera;
  std::unique_ptr<VideoWriter> video;
  if (filmed) {
    RenderOptions render;
    render.segmentation = false;
    camera = std::make_unique<RgbdCamera>(world, "viewer", options.video_width, options.video_height, render);
  }
  if (!options.record_path.empty())
    video = std::make_unique<VideoWriter>(options.record_path, options.video_width, options.video_height, 30.0);

  // Compute time per module call; the sinks are looked up once, not every tick.
  std::map<std::string, std::vector<double>> ms;
  std::vector<double>& ms_physics = ms["physics"];
  const char* trace = std::getenv("HANDOVER_TRACE");
  const long trace_every = trace && trace[0] == '2' ? 20 : 250;
  const long tracking_every = std::max(1L, ticksOf(1 / config.body_tracking.rate_hz, dt));
  const long frame_every = ticksOf(1 / 30.0, dt);
  const long limit = ticksOf(effectiveTimeLimit(config), dt);

  const std::vector<HandPrimitive> hand_shape = scenario.hand.posed(scenario.holdingWay().grip);
  std::vector<Pose> frames;
  std::vector<Eigen::Vector4d> robot_spheres(collision.spheres.size());  // base frame centre, radius
  auto updateRobotSpheres = [&](const Vec7& q) {
    chain.forward(q, frames);
    collision.place(frames, robot_spheres);
  };
  MotionMetrics motion;
  double min_hand_distance = std::numeric_limits<double>::infinity();
  int occlusion_checks = 0, occluded = 0;
  std::vector<long> occluded_ticks;  // tracking ticks with the camera-palm line through the robot
  std::vector<long> approach_ticks;  // ticks the task spent in Approach

  EpisodeResult result;
  result.scenario = scenario.name;
  result.method = method.name;
  result.motion = motionName(method.motion);
  result.seed = seed;
  result.config_fingerprint = configFingerprint(config);
  result.scenario_fingerprint = fingerprintHex(scenario.fingerprint);
  result.version = programVersion();
  RobotState state;
  RgbdFrame frame;
  bool opening_checked = false;
  std::optional<HandoverSimSuccess> handoversim;
  if (config.protocol == "handoversim") handoversim.emplace(config.handoversim, config.pipeline.task.place_position);
  TaskState traced_state = TaskState::kWait;

  long k = 0;
  for (; k <= limit; ++k) {
    robot.read(state);
    const double t = state.time;
    perception->tick(k, state, pipeline);
    if (pipeline.update(state) != ReturnType::kOk) {
      if (trace && result.rejected_commands < 20) std::fprintf(stderr, "%6.3f refused: %s\n", t, robot.lastError().c_str());
      ++result.rejected_commands;
    }
    {
      ScopedTimer timer(ms_physics);
      world.step();
    }

    if (trace && task.state() != traced_state) {
      traced_state = task.state();
      std::fprintf(stderr, "%6.3f -> %s", t, taskStateName(traced_state));
      if (traced_state == TaskState::kGraspForward && task.target()) {
        const Pose& G = task.target()->T_base_grasp;
        const Eigen::Quaterniond q(G.linear());
        std::fprintf(stderr, " grasp %d at %.4f %.4f %.4f quat %.4f %.4f %.4f %.4f", task.target()->id, G.translation().x(),
                     G.translation().y(), G.translation().z(), q.w(), q.x(), q.y(), q.z());
      }
      std::fprintf(stderr, "\n");
    }
    if (trace && k % trace_every == 0) {
      const Pose T = robot.tcpPoseTruth();
      const GripperState gs = robot.readOnce();
      const ObjectContacts& oc = handover->monitor().objectContacts();
      std::fprintf(stderr, "%6.2f %-14s tcp %.3f %.3f %.3f width %.4f%s%s%s%s F %.1f", t, taskStateName(task.state()),
                   T.translation().x(), T.translation().y(), T.translation().z(), gs.width, gs.busy ? " busy" : "",
                   oc.left_finger ? " L" : "", oc.right_finger ? " R" : "", oc.robot_other ? " other" : "",
                   state.O_F_ext_hat_K.head<3>().norm());
      const MotionRequest& request = pipeline.lastRequest();
      if (!request.tcp_goals.empty()) {
        const Pose& G = request.tcp_goals.front();
        std::fprintf(stderr, " goal %.3f %.3f %.3f d %.3f ang %.1f n %zu", G.translation().x(), G.translation().y(), G.translation().z(),
                     (G.translation() - T.translation()).norm(), Eigen::AngleAxisd(G.linear().transpose() * T.linear()).angle() * 57.3, request.tcp_goals.size());
      }
      std::fprintf(stderr, "\n");
    }
    if (task.state() == TaskState::kApproach) approach_ticks.push_back(k);
    // Metrics, from the robot's first move on.
    const bool working = task.times().approach_started >= 0;
    if (working) motion.add(robot.tcpPoseTruth().translation(), motionPhase(task.state()));
    const bool distance_tick = working && k % 10 == 0, occlusion_tick = k % tracking_every == 0;
    if (distance_tick || occlusion_tick) updateRobotSpheres(state.q);
    const Pose T_palm = handover->human().palmPose();
    if (distance_tick)
      for (const Eigen::Vector4d& s : robot_spheres)
        min_hand_distance = std::min(min_hand_distance, handDistance(hand_shape, T_palm, s.head<3>()) - s[3]);
    if (occlusion_tick) {
      bool blocked = false;
      for (const Eigen::Vector4d& s : robot_spheres)
        blocked = blocked || geometry::segmentSphereDistance(scene.camera.position, T_palm.translation(), s.head<3>(), s[3]) < 0;
      if (blocked) occluded_ticks.push_back(k);
      if (working) {
        ++occlusion_checks;
        occluded += blocked;
      }
    }
    if (camera && k % frame_every == 0 && camera->capture(frame)) {
      if (video) video->write(frame);
      if (options.frame_sink) options.frame_sink(frame, t, taskStateName(task.state()));
    }

    // Outcome.
    const HandoverMonitor& monitor = handover->monitor();
    if (!monitor.contacts().empty()) {
      result.failure = "hand_contact";
      break;
    }
    if (handoversim) {
      const ObjectContacts& oc = monitor.objectContacts();
      if (handoversim->update(t, monitor.released(), oc.left_finger && oc.right_finger, robot.tcpPoseTruth().translation())) {
        result.success = true;
        break;
      }
      if (monitor.dropped()) {
        result.failure = "object_drop";
        break;
      }
      continue;  // no place rule, no no_grasp failure: HandoverSim has neither
    }
    if (task.state() == TaskState::kDropOpen && !opening_checked) {
      opening_checked = true;
      const double gap = (handover->objectPose().translation() - robot.tcpPoseTruth().translation()).norm();
      if (!monitor.released() || gap > config.place_hold_distance + scenario.object.boundingRadius()) {
        result.failure = "object_drop";
        break;
      }
    }
    if (task.times().placed >= 0) {  // checked above: held by the robot alone, at the place pose
      result.success = true;
      break;
    }
    if (monitor.dropped()) {
      result.failure = "object_drop";
      break;
    }
    if (task.presentedWithoutGrasp(t) >= config.no_grasp_s) {
      result.failure = "no_grasp";
      break;
    }
  }
  if (!result.success && result.failure.empty()) result.failure = "timeout";
  if (video) video->finish();
  if (recorder)
    recorder->finish({known.table, known.camera}, "scenario " + scenario.name + ", method " + method.name + ", seed " +
                                                      std::to_string(seed) + ", " + programVersion());

  const double t0 = handover->human().motion().handoverPoseTime();
  const TaskTimes& times = task.times();
  if (result.success) {
    result.approach_time_s = times.closing_started - t0;
    // Under HandoverSim's protocol a success can come before the retreat ends: no total time then.
    if (times.retreat_done >= 0) result.total_time_s = times.retreat_done - t0;
  }
  result.grasp_attempts = task.graspAttempts();
  result.tcp_speed = motion.speed();
  result.tcp_acc = motion.acceleration();
  result.tcp_jerk = motion.jerk();
  for (int p = 0; p < kMotionPhases; ++p) result.tcp_jerk_by_phase[p] = motion.jerk(static_cast<MotionPhase>(p));
  result.min_hand_distance_m = std::isfinite(min_hand_distance) ? min_hand_distance : -1;
  result.occluded_fraction = occlusion_checks ? static_cast<double>(occluded) / occlusion_checks : 0;
  result.events = handover->monitor().events();
  result.contacts = handover->monitor().contacts();
  for (const auto& [module, samples] : pipeline.computeTimes()) ms[module] = samples;
  for (const auto& [module, samples] : perception->computeTimes()) ms[module] = samples;
  result.perception = config.perception;
  result.tracking = trackingStats(perception->tracking(), occluded_ticks);
  result.segmentation = segmentationStats(perception->segmentation(), approach_ticks);
  for (auto& [module, samples] : ms) {
    result.compute.push_back({module, summarize(samples)});
    // The robot's own compute (HandoverSim's planning time): all but the simulator's physics and rendering.
    if (module != "physics" && module != "render")
      for (double v : samples) result.planning_time_s += v / 1000;
  }
  result.protocol = config.protocol;
  if (result.success && handoversim) result.execution_time_s = world.time();
  result.sim_time_s = world.time();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  result.task_log = task.log();
  return result;
}

}  // namespace handover
