// Reachability of a grasp set: the shipped learned model scoring 100 grasps in one batch against
// IkReachability solving them (issue target: the learned model within 0.5 robot-scene physics steps).
#include <benchmark/benchmark.h>

#include <random>

#include "benchmarks/micro/local_yardstick.h"
#include "benchmarks/micro/yardstick.h"
#include "controller/common/scenes_dir.h"
#include "controller/learned/learned_reachability.h"
#include "controller/learned/pose_features.h"
#include "controller/task/ik_reachability.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

// 100 grasp-like poses around the handover zone, the gripper pointing away from the base.
std::vector<Pose> grasps() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Pose> poses;
  for (int i = 0; i < 100; ++i) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(0.55 + 0.1 * u(rng), 0.25 * u(rng), 0.3 + 0.1 * u(rng));
    T.linear() = (Eigen::AngleAxisd(0.6 * u(rng), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(1.57 + 0.5 * u(rng), Eigen::Vector3d::UnitY()))
                     .toRotationMatrix();
    poses.push_back(T);
  }
  return poses;
}

void BM_LearnedReachability100Grasps(benchmark::State& state) {
  const LearnedReachability model = LearnedReachability::load(shippedReachabilityModel(scenesDir()));
  const std::vector<Pose> poses = grasps();
  std::vector<double> scores;
  LocalYardstick unit;
  for (auto _ : state) {
    model.scoreBatch(poses, scores);
    benchmark::DoNotOptimize(scores.data());
    unit.between(state);
  }
  unit.report(state);
}
BENCHMARK(BM_LearnedReachability100Grasps)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

// The same network by its Eigen reference (Mlp::forward), which the lanes replaced: before and after.
void BM_LearnedReachability100GraspsEigen(benchmark::State& state) {
  const LearnedReachability model = LearnedReachability::load(shippedReachabilityModel(scenesDir()));
  const std::vector<Pose> poses = grasps();
  Mlp::Matrix x(model.net().inputs(), static_cast<Eigen::Index>(poses.size()));
  Mlp::Vector y;
  std::vector<Mlp::Matrix> work;
  LocalYardstick unit;
  for (auto _ : state) {
    for (size_t i = 0; i < poses.size(); ++i) poseFeatures(model.net().encoding(), poses[i], x.col(static_cast<Eigen::Index>(i)).data());
    model.net().forward(x, y, work);
    benchmark::DoNotOptimize(y.data());
    unit.between(state);
  }
  unit.report(state);
}
BENCHMARK(BM_LearnedReachability100GraspsEigen)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

void BM_IkReachability100Grasps(benchmark::State& state) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const IkReachability ik(chain, defaultIkSeeds());
  const std::vector<Pose> poses = grasps();
  std::vector<double> scores;
  LocalYardstick unit(1);
  for (auto _ : state) {
    ik.scoreBatch(poses, scores);
    benchmark::DoNotOptimize(scores.data());
    unit.between(state);
  }
  unit.report(state);
}
BENCHMARK(BM_IkReachability100Grasps)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
