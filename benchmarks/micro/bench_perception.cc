// The vision stack's cost per call, at a scenario's handover pose (the cracker box held by its side at
// the centre, the robot at home): rendering the region around the hand and the whole frame, body
// tracking, segmentation, grasp generation on the first update and on later ones; and one simulated
// second of the stack at its rates (15 Hz tracking, 9 Hz frames and segmentation, 5 Hz grasps) beside
// one simulated second of an oracle-perception episode, whose wall time the stack should add to by at
// most half.
#include <benchmark/benchmark.h>

#include "benchmarks/harness/episode_runner.h"
#include "benchmarks/micro/yardstick.h"
#include "controller/kinematics/kinematic_chain.h"
#include "perception/vision/hand_region.h"
#include "perception/vision/vision_stack.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/rgbd_camera.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/sensors/skeleton_tracker.h"

namespace handover {
namespace {

const char* kScenario = "location_cracker_box_center_side";

struct Scene {
  Scene()
      : scenario(loadScenario(scenesDir() + "/scenarios/" + kScenario + ".yaml", scenesDir())),
        world(HandoverWorld::create(scenario)),
        urdf(loadUrdfFile(pandaUrdfPath(scenesDir()))),
        chain(KinematicChain::fromUrdf(urdf)),
        robot(world->world(), chain),
        camera(world->world(), "rgbd", config.camera_width, config.camera_height, RenderOptions{false, false}),
        tracker(*world, config.skeleton, 1),
        vision(config.vision, urdf, jointNames()) {
    world->human().placeAt(world->human().motion().handoverPoseTime());
    camera.capture(frame);
    hand = tracker.observe(0, &frame);
    region = handRegionRect(config.vision.segmentation.region, hand, camera.intrinsics(), camera.cameraPose(), 0.06);
    vision.segment(frame, pandaHome(), 0.08, hand, segmented);
  }
  std::vector<std::string> jointNames() const {
    const auto n = chain.jointNames();
    return {n.begin(), n.end()};
  }
  EpisodeConfig config;
  Scenario scenario;
  std::unique_ptr<HandoverWorld> world;
  UrdfModel urdf;
  KinematicChain chain;
  SimRobot robot;
  RgbdCamera camera;
  SkeletonTracker tracker;
  VisionStack vision;
  RgbdFrame frame;
  HandObservation hand;
  PixelRect region;
  SegmentedFrame segmented;
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_RenderHandRegion(benchmark::State& state) {
  Scene& s = scene();
  RgbdFrame frame;
  for (auto _ : state) s.camera.capture(frame, s.region);
  state.counters["pixels"] = s.region.width() * s.region.height();
}
BENCHMARK(BM_RenderHandRegion)->Unit(benchmark::kMillisecond);

void BM_RenderWholeFrame(benchmark::State& state) {
  Scene& s = scene();
  RgbdFrame frame;
  for (auto _ : state) s.camera.capture(frame);
}
BENCHMARK(BM_RenderWholeFrame)->Unit(benchmark::kMillisecond);

void BM_BodyTracking(benchmark::State& state) {
  Scene& s = scene();
  double t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.tracker.observe(t += 1 / 15.0, &s.frame));
}
BENCHMARK(BM_BodyTracking)->Unit(benchmark::kMicrosecond);

void BM_Segmentation(benchmark::State& state) {
  Scene& s = scene();
  SegmentedFrame out;
  for (auto _ : state) s.vision.segment(s.frame, pandaHome(), 0.08, s.hand, out);
}
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMillisecond);

// A fresh stack each time: the cloud and the full grasp search.
void BM_GraspGenerationFirstUpdate(benchmark::State& state) {
  Scene& s = scene();
  for (auto _ : state) {
    state.PauseTiming();
    VisionStack fresh(s.config.vision, s.urdf, s.jointNames());
    state.ResumeTiming();
    benchmark::DoNotOptimize(fresh.grasps(s.segmented));
  }
}
BENCHMARK(BM_GraspGenerationFirstUpdate)->Unit(benchmark::kMillisecond);

// Later updates: the kept grasps carried and re-placed, a third of the search.
void BM_GraspGenerationLaterUpdate(benchmark::State& state) {
  Scene& s = scene();
  VisionStack stack(s.config.vision, s.urdf, s.jointNames());
  stack.grasps(s.segmented);
  for (auto _ : state) benchmark::DoNotOptimize(stack.grasps(s.segmented));
}
BENCHMARK(BM_GraspGenerationLaterUpdate)->Unit(benchmark::kMillisecond);

// One simulated second of the stack at its rates, on the still scene.
void BM_VisionStackPerSimulatedSecond(benchmark::State& state) {
  Scene& s = scene();
  VisionStack stack(s.config.vision, s.urdf, s.jointNames());
  RgbdFrame frame;
  SegmentedFrame segmented;
  double t = 0;
  for (auto _ : state)
    for (int ms = 0; ms < 1000; ++ms) {
      if (ms % 111 == 0) {
        s.camera.capture(frame, s.region);
        stack.segment(frame, pandaHome(), 0.08, s.hand, segmented);
      }
      if (ms % 67 == 0) benchmark::DoNotOptimize(s.tracker.observe(t += 1 / 15.0, &frame));
      if (ms % 200 == 0) benchmark::DoNotOptimize(stack.grasps(segmented));
    }
}
BENCHMARK(BM_VisionStackPerSimulatedSecond)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// One simulated second of a whole episode of the same scenario with oracle perception (the MPC).
void BM_OracleEpisodePerSimulatedSecond(benchmark::State& state) {
  Scene& s = scene();
  EpisodeConfig config;
  config.perception = "oracle";
  double sim = 0;
  for (auto _ : state) sim += runEpisode(s.scenario, "mpc", 1, config).sim_time_s;
  // The ratio report divides the time per iteration by this: per simulated second.
  state.counters["sim_s_per_iteration"] = sim / static_cast<double>(state.iterations());
}
BENCHMARK(BM_OracleEpisodePerSimulatedSecond)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
