#pragma once
// Sampling-based MPC (MPPI as in STORM) over joint accelerations, rolled out with the kinematic double
// integrator v += a dt, q += v dt, particles in float SIMD lanes. It knows no cost by name: it sums the
// terms it is given.
//
// Each iteration: particles = mean + fixed smooth noise (plus the mean itself, the previous best and
// all-zero sequences), clamped to the acceleration limits; roll out; weights softmax(-cost / beta);
// mean <- (1 - step) mean + step * sum w_i a_i. shift() moves the plan one step on (the last repeats).
#include <memory>
#include <random>
#include <vector>

#include "controller/kinematics/kinematic_chain.h"
#include "controller/mpc/cost_factory.h"
#include "controller/mpc/cost_term.h"
#include "controller/mpc/mpc_config.h"
#include "controller/mpc/worker_pool.h"

namespace handover {

class Mppi {
 public:
  Mppi(const KinematicChain& chain, const CollisionModel& collision, const MppiConfig& config,
       const CostsConfig& costs = {});

  // One optimisation iteration from the state at the start of the plan.
  void iterate(const Vec7& q, const Vec7& dq, const MpcGoals& goals);
  // The plan's first acceleration (to apply for dt[0]).
  Vec7 firstAction() const { return mean_[0]; }
  // Advance the plan by one step: call after applying firstAction() for dt[0].
  void shift();
  // Back to a zero plan (new task).
  void reset();
  // An action sequence (one acceleration per step) to evaluate as one more particle until the next
  // shift(), e.g. an ancillary controller's guess; clamped like every particle. It takes the first noisy
  // particle's place, so without one nothing changes. Throws std::invalid_argument for a wrong length.
  void propose(std::vector<Vec7> accelerations);

  // One more term after the configured ones (e.g. a benchmark's copy of one that discards its cost, to
  // time that term inside the iteration). Throws std::invalid_argument for a null term.
  void addTerm(std::unique_ptr<CostTerm> term);

  int horizon() const { return static_cast<int>(config_.dt.size()); }
  int numBlocks() const { return blocks_; }
  const std::vector<Vec7>& mean() const { return mean_; }
  double bestCost() const { return best_cost_; }
  const std::vector<double>& particleCosts() const { return costs_; }
  const std::vector<std::unique_ptr<CostTerm>>& terms() const { return terms_; }
  const MppiConfig& config() const { return config_; }

  // The cost of particle `p`'s current action sequence recomputed in double precision, one term at a time
  // (for checking the SIMD path); `per_term` receives each term's sum over the horizon.
  double referenceCost(int p, const Vec7& q, const Vec7& dq, const MpcGoals& goals, std::vector<double>* per_term) const;
  // Rolls out block `b` and adds each term's cost over the horizon to `per_term` (its size: terms()).
  void rolloutBlock(int b, const Vec7& q, const Vec7& dq, std::vector<simd::vf>* per_term = nullptr);
  double action(int p, int t, int j) const { return actions_[index(p / simd::kLanes, t, j)][p % simd::kLanes]; }

 private:
  size_t index(int block, int t, int j) const { return (static_cast<size_t>(block) * horizon() + t) * kDof + j; }
  void sampleBlock(int b, bool first);
  void prefetchBlock(int b, int locality) const;
  void rolloutBlock(int b, const Vec7& q, const Vec7& dq, StepKinematics<simd::vf>& k, std::vector<simd::vf>* per_term = nullptr);
  void drawNoise();

  // A fixed run of blocks (kSumGroups of them, whatever the thread count, so that the sums' rounding does
  // not depend on it): the weights relative to its least cost, their sum and the weighted action sums.
  static constexpr int kSumGroups = 8;
  struct SumGroup {
    int first, end;  // blocks
    double least, z;
    std::vector<float> sum;  // [step][joint]
  };

  // Each worker's own buffers (DESIGN: read-only model, per-thread data).
  struct Worker {
    std::unique_ptr<StepKinematics<simd::vf>> step;
    std::vector<simd::vf> lanes;  // a group's weighted sums before the lanes are added
  };
  void sumGroup(SumGroup& group, Worker& worker);

  MppiConfig config_;
  RolloutKinematics kin_;
  std::vector<std::unique_ptr<CostTerm>> terms_;
  Vec7 acc_limit_;
  int blocks_;
  std::vector<double> time_left_;
  std::vector<simd::vf> actions_;  // [block][step][joint]
  std::vector<Vec7> mean_, best_, proposal_;
  std::vector<double> costs_;
  std::vector<SumGroup> groups_;  // threads split the groups
  double best_cost_ = 0;
  std::mt19937_64 rng_;
  std::vector<float> pool_;  // [sequence][step][joint]
  int pool_size_ = 0;
  std::vector<float> zeros_;  // one all-zero sequence, for the particles without noise
  std::vector<float> mean_f_, limit_f_;  // [step][joint]: this iteration's mean and the limits, in float
  std::vector<int> picks_;  // this iteration's pool sequence per particle (-1: no noise)
  PreparedGoals<float> goals_f_;
  std::vector<Worker> workers_;
  std::unique_ptr<WorkerPool> threads_;  // with threads > 1
};

}  // namespace handover
