// One full MPPI iteration (sample, roll out, every cost, update) at 500 particles x 30 steps, on one
// and on two threads (wall time); the kinematics of one rollout step; each cost term on its own.
#include <benchmark/benchmark.h>

#include <chrono>

#include "benchmarks/harness/yardstick_scene.h"
#include "benchmarks/micro/local_yardstick.h"
#include "benchmarks/micro/yardstick.h"

#include "controller/mpc/cost_factory.h"
#include "controller/mpc/mppi.h"
#include "controller/robot/panda_constants.h"
#include "controller/motion/line_proposal.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

struct Problem {
  KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenesDir()), chain);
  MpcGoals goals;
  Problem() {
    Pose goal = chain.tipPose(pandaHome());
    goal.translation() += Eigen::Vector3d(0.25, 0.2, -0.15);
    goals.tcp_goals = {goal};
    // The palm sphere and the capsules an episode's tracked joints give (fingers, thumb, forearm).
    const Eigen::Vector3d palm = goal.translation() + Eigen::Vector3d(0.1, 0, 0);
    goals.hand = HandObstacle{palm, 0.07};
    goals.hand->addCapsule({palm, palm + Eigen::Vector3d(-0.02, 0.0, 0.09), 0.03});
    goals.hand->addCapsule({palm, palm + Eigen::Vector3d(-0.03, -0.06, 0.03), 0.025});
    goals.hand->addCapsule({palm + Eigen::Vector3d(0.05, 0, -0.02), palm + Eigen::Vector3d(0.3, 0, -0.08), 0.045});
    goals.camera = Eigen::Vector3d(0.1, -1.1, 0.9);
    goals.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  }
};

// Plain iterations from home at rest, timed with the unit measured beside them.
void timeIterations(benchmark::State& state, Mppi& mppi, const MpcGoals& goals) {
  const Vec7 q = pandaHome(), dq = Vec7::Zero();
  LocalYardstick unit;
  for (auto _ : state) {
    mppi.iterate(q, dq, goals);
    benchmark::DoNotOptimize(mppi.firstAction());
    unit.between(state);
  }
  unit.report(state);
}

// range(0): threads (the particle blocks split between them; results do not depend on it).
void BM_MppiIteration(benchmark::State& state) {
  Problem p;
  MppiConfig config;
  config.threads = static_cast<int>(state.range(0));
  Mppi mppi(p.chain, p.collision, config);
  timeIterations(state, mppi, p.goals);
  // Per rollout state: the inverse rate of particle-steps, in seconds (shown with the time unit's prefix).
  const double states = static_cast<double>(mppi.config().particles) * mppi.horizon();
  state.counters["s_per_particle_step"] = benchmark::Counter(states * static_cast<double>(state.iterations()),
                                                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MppiIteration)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_MppiIteration)->Name("BM_MppiIterationTwoThreads")->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// The same iteration with the episode's line proposal computed and evaluated as one particle (what the
// MPC does once per 20 ms control step).
// range(0): threads.
void BM_MppiIterationWithProposal(benchmark::State& state) {
  Problem p;
  MppiConfig config;
  config.threads = static_cast<int>(state.range(0));
  Mppi mppi(p.chain, p.collision, config);
  const auto proposer = lineProposer(p.chain, config.dt);
  const Vec7 q = pandaHome(), dq = Vec7::Zero();
  LocalYardstick unit;
  for (auto _ : state) {
    mppi.propose(proposer(q, dq, p.goals));
    mppi.iterate(q, dq, p.goals);
    benchmark::DoNotOptimize(mppi.firstAction());
    unit.between(state);
  }
  unit.report(state);
}
BENCHMARK(BM_MppiIterationWithProposal)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_MppiIterationWithProposal)->Name("BM_MppiIterationWithProposalTwoThreads")->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// Iterations once the plan heads for the goal (warmed up with proposals), timed with the unit beside them.
void timeMovingPlan(benchmark::State& state, const CostsConfig& costs) {
  Problem p;
  MppiConfig config;
  Mppi mppi(p.chain, p.collision, config, costs);
  const auto proposer = lineProposer(p.chain, config.dt);
  const Vec7 q = pandaHome(), dq = Vec7::Zero();
  for (int i = 0; i < 50; ++i) {
    mppi.propose(proposer(q, dq, p.goals));
    mppi.iterate(q, dq, p.goals);
  }
  timeIterations(state, mppi, p.goals);
}

// A plain iteration of the moving plan: the arm sweeps toward the hand sphere, so the collision terms
// cull less than from a plan at rest.
void BM_MppiIterationMovingPlan(benchmark::State& state) { timeMovingPlan(state, CostsConfig{}); }
BENCHMARK(BM_MppiIterationMovingPlan)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// The moving plan's iteration with one cost term switched off (range(0): its index in costTermNames()):
// the difference to BM_MppiIterationMovingPlan is that term's share of an iteration, culling included.
void BM_MppiIterationMovingPlanWithout(benchmark::State& state) {
  CostsConfig costs;
  const std::string name = costTermNames().at(state.range(0));
  setTermEnabled(costs, name, false);
  timeMovingPlan(state, costs);
  state.SetLabel("without " + name);
}
BENCHMARK(BM_MppiIterationMovingPlanWithout)->DenseRange(0, static_cast<int>(costTermNames().size()) - 1)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

// A copy of a term whose cost is thrown away while `on`: the plan stays what it would be without it.
class ShadowTerm final : public CostTerm {
 public:
  explicit ShadowTerm(const CostTerm& term) : term_(term), name_(term.name() + " (copy)") {}
  const std::string& name() const override { return name_; }
  void add(const StepKinematics<simd::vf>& k, const PreparedGoals<float>& g, simd::vf&) const override {
    if (!on) return;
    simd::vf discarded{};
    term_.add(k, g, discarded);
    benchmark::DoNotOptimize(discarded);
  }
  void add(const StepKinematics<double>& k, const PreparedGoals<double>& g, double&) const override {
    double discarded = 0;
    if (on) term_.add(k, g, discarded);
    benchmark::DoNotOptimize(discarded);
  }
  bool on = false;

 private:
  const CostTerm& term_;
  std::string name_;
};

// Each term's cost inside the moving plan's iteration (range(0): its index in costTermNames()): iterations
// with a discarded copy of the term and without it, alternated, the same plan either way; term_us and
// term_steps (in the unit measured beside it) are the difference per iteration. Unlike ...Without/N it
// leaves the plan, and so every other term's culling, as it is; the copy finds the sphere centres that the
// term itself computed, so a collision term's share of them is not in its figure. The time shown is both
// iterations together.
void BM_CostTermInPlace(benchmark::State& state) {
  Problem p;
  MppiConfig config;
  Mppi mppi(p.chain, p.collision, config);
  const auto proposer = lineProposer(p.chain, config.dt);
  const Vec7 q = pandaHome(), dq = Vec7::Zero();
  for (int i = 0; i < 50; ++i) {
    mppi.propose(proposer(q, dq, p.goals));
    mppi.iterate(q, dq, p.goals);
  }
  auto copy = std::make_unique<ShadowTerm>(*mppi.terms().at(state.range(0)));
  ShadowTerm& shadow = *copy;
  mppi.addTerm(std::move(copy));
  LocalYardstick unit;
  double with = 0, without = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    shadow.on = false;
    const auto t0 = Clock::now();
    mppi.iterate(q, dq, p.goals);
    const auto t1 = Clock::now();
    shadow.on = true;
    mppi.iterate(q, dq, p.goals);
    const auto t2 = Clock::now();
    without += std::chrono::duration<double>(t1 - t0).count();
    with += std::chrono::duration<double>(t2 - t1).count();
    unit.between(state);
  }
  const double per_iteration = (with - without) / static_cast<double>(state.iterations());
  state.counters["term_us"] = per_iteration * 1e6;
  if (unit.seconds() > 0) state.counters["term_steps"] = per_iteration / unit.seconds();
  state.SetLabel(shadow.name());
}
BENCHMARK(BM_CostTermInPlace)->DenseRange(0, static_cast<int>(costTermNames().size()) - 1)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

// The iteration with every cost term switched off: sampling, kinematics and the update, the floor under
// the terms.
void BM_MppiIterationNoTerms(benchmark::State& state) {
  Problem p;
  CostsConfig costs;
  for (const std::string& name : costTermNames()) setTermEnabled(costs, name, false);
  Mppi mppi(p.chain, p.collision, MppiConfig{}, costs);
  timeIterations(state, mppi, p.goals);
}
BENCHMARK(BM_MppiIterationNoTerms)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

void BM_LineProposal(benchmark::State& state) {
  Problem p;
  const std::vector<double> dt = MppiConfig{}.dt;
  for (auto _ : state) benchmark::DoNotOptimize(lineProposal(p.chain, pandaHome(), Vec7::Zero(), p.goals.tcp_goals[0], dt));
}
BENCHMARK(BM_LineProposal)->Unit(benchmark::kMicrosecond);

void BM_RolloutStepKinematics(benchmark::State& state) {
  Problem p;
  RolloutKinematics kin(p.chain, p.collision);
  auto k = std::make_unique<StepKinematics<simd::vf>>();
  for (int j = 0; j < kDof; ++j) k->q[j] = simd::splat(static_cast<float>(pandaHome()[j]));
  for (auto _ : state) {
    kin.compute(*k);
    benchmark::DoNotOptimize(k->tcp_p[0]);
  }
  state.SetLabel(std::to_string(simd::kLanes) + " particles per call");
}
BENCHMARK(BM_RolloutStepKinematics);

void BM_CostTerm(benchmark::State& state) {
  Problem p;
  RolloutKinematics kin(p.chain, p.collision);
  const auto terms = makeCostTerms(CostsConfig{}, kin, p.chain.limits());
  const CostTerm& term = *terms.at(state.range(0));
  auto k = std::make_unique<StepKinematics<simd::vf>>();
  for (int j = 0; j < kDof; ++j) {
    k->q[j] = simd::splat(static_cast<float>(pandaHome()[j]));
    k->dq[j] = simd::splat(0.3f);
  }
  k->time_left = 0.5;
  kin.compute(*k);
  PreparedGoals<float> g;
  g.prepare(p.goals);
  for (auto _ : state) {
    simd::vf cost{};
    term.add(*k, g, cost);
    benchmark::DoNotOptimize(cost);
  }
  state.SetLabel(term.name() + ", " + std::to_string(simd::kLanes) + " particles per call");
}
BENCHMARK(BM_CostTerm)->DenseRange(0, 10);

}  // namespace
}  // namespace handover

int main(int argc, char** argv) { return handover::runBenchmarksWithRatios(argc, argv); }
