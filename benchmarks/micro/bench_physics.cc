// Physics steps per second of the robot scene: the Panda holding home through SimRobot at 1 kHz.
#include <benchmark/benchmark.h>

#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

void BM_RobotScenePhysicsStep(benchmark::State& state) {
  auto world = World::fromXml(buildSceneMjcf({}), "default scene");
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  SimRobot robot(*world, chain);
  robot.configure();
  robot.activate();
  RobotState s;
  JointVelocities cmd;
  for (auto _ : state) {
    robot.read(s);
    robot.write(cmd);
    world->step();
  }
  // Real-time factor: simulated seconds per wall second = steps/s * timestep.
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world->timestep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobotScenePhysicsStep)->MinTime(2.0);

}  // namespace
}  // namespace handover
