// Whole episodes: the cost of a simulated second of a handover, everything included (physics, the
// scripted human, perception, the pipeline, the metrics), in robot-scene physics steps. Three
// systematic scenarios, one per object, seed 1. With oracle perception the target is 2000 robot-scene
// steps per simulated second; BM_HandoverScenePhysicsStep is the handover scene's physics alone.
#include <string>

#include "benchmarks/harness/episode_runner.h"
#include "benchmarks/harness/yardstick_scene.h"
#include "benchmarks/micro/yardstick.h"
#include "controller/common/scenes_dir.h"
#include "sim/mujoco/handover_world.h"
#include "sim/mujoco/sim_robot.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

const char* kScenarios[] = {"location_cracker_box_center_side", "location_banana_left_end", "location_pepper_bottle_center_cap"};
const char* kMethods[] = {"mpc", "yang2021"};

Scenario shipped(const std::string& name) {
  return loadScenario(scenesDir() + "/scenarios/" + name + ".yaml", scenesDir());
}

// Arguments: perception (0 oracle, 1 vision), method (0 mpc, 1 yang2021).
void BM_EpisodePerSimulatedSecond(benchmark::State& state) {
  EpisodeConfig config;
  config.perception = state.range(0) == 0 ? "oracle" : "vision";
  const std::string method = kMethods[state.range(1)];
  std::vector<Scenario> scenarios;
  for (const char* name : kScenarios) scenarios.push_back(shipped(name));
  double sim = 0, yardstick = 0;
  int yardsticks = 0;
  for (auto _ : state)
    for (const Scenario& s : scenarios) {
      // This VM's speed drifts by tens of percent within minutes: the unit is measured beside each episode.
      state.PauseTiming();
      yardstick += measureYardstickStep(0.3);
      ++yardsticks;
      state.ResumeTiming();
      sim += runEpisode(s, method, 1, config).sim_time_s;
    }
  state.SetLabel(config.perception + " " + method);
  state.counters["sim_s_per_iteration"] = sim / static_cast<double>(state.iterations());  // ratios per simulated second
  state.counters["yardstick_s"] = yardstick / yardsticks;
}
BENCHMARK(BM_EpisodePerSimulatedSecond)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// One physics step of the handover scene: the Panda holding home, the human holding the cracker box at
// the handover pose (its script runs).
void BM_HandoverScenePhysicsStep(benchmark::State& state) {
  auto handover = HandoverWorld::create(shipped(kScenarios[0]));
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  SimRobot robot(handover->world(), chain);
  robot.configure();
  robot.activate();
  RobotState s;
  JointVelocities cmd;
  for (int i = 0; i < 3000; ++i) {  // the hand reaches the handover pose
    robot.read(s);
    robot.write(cmd);
    handover->world().step();
  }
  for (auto _ : state) {
    robot.read(s);
    robot.write(cmd);
    handover->world().step();
  }
}
BENCHMARK(BM_HandoverScenePhysicsStep)->MinTime(1.0);

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
