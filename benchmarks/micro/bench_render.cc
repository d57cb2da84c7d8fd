// RGBD frame time (colour + depth, with or without segmentation) of the default scene, from 160x90 to
// 1280x720: a frame costs a fixed part (scene update, geometry) and a part per pixel.
#include <benchmark/benchmark.h>

#include "benchmarks/micro/yardstick.h"

#include "sim/mujoco/rgbd_camera.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

void BM_RgbdFrame(benchmark::State& state) {
  SceneConfig config;
  config.camera.width = static_cast<int>(state.range(0));
  config.camera.height = static_cast<int>(state.range(1));
  auto world = World::fromXml(buildSceneMjcf(config), "default scene");
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  SimRobot robot(*world, chain);
  RenderOptions options;
  options.segmentation = state.range(2) != 0;
  RgbdCamera camera(*world, config.camera.name, config.camera.width, config.camera.height, options);
  RgbdFrame frame;
  for (auto _ : state) {
    camera.capture(frame);
    benchmark::DoNotOptimize(frame.depth.data());
  }
}
// Arguments: width, height, with segmentation.
BENCHMARK(BM_RgbdFrame)->Args({320, 180, 0})->Args({160, 90, 0})->Args({640, 360, 1})->Args({640, 360, 0})->Args({1280, 720, 1})->Args({1280, 720, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
