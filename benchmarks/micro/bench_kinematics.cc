// FK plus TCP Jacobian per call, from the URDF chain.
#include <benchmark/benchmark.h>

#include "benchmarks/micro/yardstick.h"

#include <random>

#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

std::vector<Vec7> randomConfigurations(const KinematicChain& chain, int n) {
  std::mt19937 rng(7);
  std::vector<Vec7> qs(n);
  for (Vec7& q : qs)
    for (int i = 0; i < kDof; ++i)
      q[i] = std::uniform_real_distribution<double>(chain.limits().q_min[i], chain.limits().q_max[i])(rng);
  return qs;
}

void BM_TipPoseJacobian(benchmark::State& state) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const auto qs = randomConfigurations(chain, 1024);
  Pose T;
  Mat6x7 J;
  size_t i = 0;
  for (auto _ : state) {
    chain.tipPoseJacobian(qs[i++ & 1023], T, J);
    benchmark::DoNotOptimize(T);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_TipPoseJacobian);

void BM_ForwardAllFrames(benchmark::State& state) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const auto qs = randomConfigurations(chain, 1024);
  std::vector<Pose> frames;
  size_t i = 0;
  for (auto _ : state) {
    chain.forward(qs[i++ & 1023], frames);
    benchmark::DoNotOptimize(frames.data());
  }
}
BENCHMARK(BM_ForwardAllFrames);

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
