#include "controller/mpc/mppi.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "controller/mpc/cost_factory.h"

namespace handover {
namespace {

// Catmull-Rom through evenly spaced knots, sampled at `n` points.
std::vector<double> smoothCurve(const std::vector<double>& knots, int n) {
  std::vector<double> out(n);
  const int k = static_cast<int>(knots.size());
  for (int i = 0; i < n; ++i) {
    const double u = n == 1 ? 0.0 : static_cast<double>(i) * (k - 1) / (n - 1);
    const int s = std::min(static_cast<int>(u), k - 2);
    const double t = u - s;
    const double p0 = knots[std::max(s - 1, 0)], p1 = knots[s], p2 = knots[s + 1], p3 = knots[std::min(s + 2, k - 1)];
    out[i] = 0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  }
  return out;
}

}  // namespace

Mppi::Mppi(const KinematicChain& chain, const CollisionModel& collision, const MppiConfig& config, const CostsConfig& costs)
    : config_(config), kin_(chain, collision), terms_(makeCostTerms(costs, kin_, chain.limits())),
      acc_limit_(config.acceleration_scale * chain.limits().ddq_max),
      blocks_((config.particles + simd::kLanes - 1) / simd::kLanes) {
  const int H = horizon();
  time_left_.resize(H);
  double left = 0;
  for (int t = H - 1; t >= 0; --t) {
    time_left_[t] = left;
    left += config.dt[t];
  }
  if (config.threads < 1) throw std::invalid_argument("Mppi: threads must be at least 1");
  workers_.resize(config.threads);
  for (Worker& w : workers_) {
    w.step = std::make_unique<StepKinematics<simd::vf>>();
    w.lanes.resize(static_cast<size_t>(H) * kDof);
  }
  zeros_.assign(static_cast<size_t>(H) * kDof, 0.0f);
  mean_f_.assign(static_cast<size_t>(H) * kDof, 0.0f);
  limit_f_.resize(static_cast<size_t>(H) * kDof);
  for (int t = 0; t < H; ++t)
    for (int j = 0; j < kDof; ++j) limit_f_[static_cast<size_t>(t) * kDof + j] = static_cast<float>(acc_limit_[j]);
  if (config.threads > 1) threads_ = std::make_unique<WorkerPool>(config.threads);
  rng_.seed(config.seed);
  drawNoise();
  actions_.assign(static_cast<size_t>(blocks_) * H * kDof, simd::vf{});
  costs_.assign(static_cast<size_t>(blocks_) * simd::kLanes, 0.0);
  const int groups = std::min(kSumGroups, blocks_);
  for (int g = 0; g < groups; ++g)
    groups_.push_back({blocks_ * g / groups, blocks_ * (g + 1) / groups, 0.0, 0.0,
                       std::vector<float>(static_cast<size_t>(H) * kDof)});
  reset();
}

// A pool of smooth noise sequences, drawn once from the seed; each iteration every noisy particle takes one
// of them (at random with resample_noise, else always the same). Particle 0 is the mean, 1 the previous
// best and the next `zero_sequences` are all zero: they get none.
void Mppi::drawNoise() {
  const int H = horizon();
  if (pool_.empty()) {
    std::normal_distribution<double> normal(0.0, config_.noise_std);
    std::vector<double> knots(config_.noise_knots);
    pool_size_ = config_.resample_noise ? 4 * config_.particles : config_.particles;
    pool_.resize(static_cast<size_t>(pool_size_) * kDof * H);
    for (int s = 0; s < pool_size_; ++s)
      for (int j = 0; j < kDof; ++j) {
        for (double& v : knots) v = normal(rng_);
        const std::vector<double> curve = smoothCurve(knots, H);
        for (int t = 0; t < H; ++t) pool_[(static_cast<size_t>(s) * H + t) * kDof + j] = static_cast<float>(curve[t]);
      }
  }
  std::uniform_int_distribution<int> pick(0, pool_size_ - 1);
  picks_.assign(config_.particles, -1);  // -1: no noise
  for (int p = 2 + config_.zero_sequences; p < config_.particles; ++p) picks_[p] = config_.resample_noise ? pick(rng_) : p;
}

void Mppi::reset() {
  mean_.assign(horizon(), Vec7::Zero());
  best_ = mean_;
}

void Mppi::propose(std::vector<Vec7> accelerations) {
  if (!accelerations.empty() && static_cast<int>(accelerations.size()) != horizon())
    throw std::invalid_argument("Mppi::propose: one acceleration per horizon step is needed");
  proposal_ = std::move(accelerations);
}

void Mppi::addTerm(std::unique_ptr<CostTerm> term) {
  if (!term) throw std::invalid_argument("Mppi::addTerm: null term");
  terms_.push_back(std::move(term));
}

void Mppi::shift() {
  proposal_.clear();
  std::rotate(mean_.begin(), mean_.begin() + 1, mean_.end());
  mean_.back() = mean_[mean_.size() - 2];
  std::rotate(best_.begin(), best_.begin() + 1, best_.end());
  best_.back() = best_[best_.size() - 2];
}

// Brings block `b`'s noise sequences towards the core (locality as __builtin_prefetch's: 3 L1, 2 L2).
void Mppi::prefetchBlock(int b, int locality) const {
  const size_t bytes = static_cast<size_t>(kDof) * horizon() * sizeof(float);
  for (int p = b * simd::kLanes; p < std::min((b + 1) * simd::kLanes, config_.particles); ++p) {
    if (picks_[p] < 0) continue;
    const char* at = reinterpret_cast<const char*>(&pool_[picks_[p] * bytes / sizeof(float)]);
    for (size_t i = 0; i < bytes; i += 64) {
      if (locality == 3) __builtin_prefetch(at + i, 0, 3);
      else __builtin_prefetch(at + i, 0, 2);
    }
  }
}

// Block `b`'s action sequences: mean + its particles' pool noise, clamped (particle 1: the previous best;
// the zero sequences: zero). Each particle's sequence is one row of kLanes x (steps x joints) floats;
// transposed kLanes columns at a time in registers, it becomes the lanes. The pool outgrows the L2 cache
// and is read at random: the next block's sequences are prefetched while this block rolls out (the
// first block of a worker's share, into L1 first).
void Mppi::sampleBlock(int b, bool first) {
  using simd::kLanes;
  using simd::vf;
  const int n = horizon() * kDof;
  const float* rows[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    const int p = b * kLanes + l;
    rows[l] = p >= config_.particles || picks_[p] < 0 ? zeros_.data() : &pool_[static_cast<size_t>(picks_[p]) * n];
  }
  if (first) prefetchBlock(b, 3);
  if (b + 1 < blocks_) prefetchBlock(b + 1, 2);
  vf* actions = &actions_[index(b, 0, 0)];
  auto columns = [&](int c) {  // columns c .. c + kLanes
    vf m[kLanes];
    for (int l = 0; l < kLanes; ++l) __builtin_memcpy(&m[l], rows[l] + c, sizeof(vf));
    simd::transpose(m);
    for (int i = 0; i < kLanes; ++i) {
      const float lim = limit_f_[c + i];
      actions[c + i] = simd::vmin(simd::vmax(mean_f_[c + i] + m[i], simd::splat(-lim)), simd::splat(lim));
    }
  };
  int c = 0;
  for (; c + kLanes <= n; c += kLanes) columns(c);
  if (c < n) {
    if (n >= kLanes) {
      columns(n - kLanes);  // the last columns again, overlapping: same values
    } else {
      for (int i = 0; i < n; ++i) {
        vf noise;
        for (int l = 0; l < kLanes; ++l) noise[l] = rows[l][i];
        actions[i] = simd::vmin(simd::vmax(mean_f_[i] + noise, simd::splat(-limit_f_[i])), simd::splat(limit_f_[i]));
      }
    }
  }
  const int H = horizon();
  simd::lane_float* lanes = reinterpret_cast<simd::lane_float*>(actions);
  const int special = 2 + config_.zero_sequences + (proposal_.empty() ? 0 : 1);
  for (int p = std::max(b * kLanes, 1); p < std::min({(b + 1) * kLanes, special, config_.particles}); ++p) {
    const std::vector<Vec7>* sequence = p == 1 ? &best_ : p == special - 1 && !proposal_.empty() ? &proposal_ : nullptr;
    for (int t = 0; t < H; ++t)
      for (int j = 0; j < kDof; ++j)
        lanes[(t * kDof + j) * kLanes + p % kLanes] =
            sequence ? static_cast<float>(std::clamp((*sequence)[t][j], -acc_limit_[j], acc_limit_[j])) : 0.0f;
  }
}

void Mppi::rolloutBlock(int b, const Vec7& q0, const Vec7& dq0, std::vector<simd::vf>* per_term) {
  rolloutBlock(b, q0, dq0, *workers_[0].step, per_term);
}

void Mppi::rolloutBlock(int b, const Vec7& q0, const Vec7& dq0, StepKinematics<simd::vf>& k,
                        std::vector<simd::vf>* per_term) {
  using simd::vf;
  for (int j = 0; j < kDof; ++j) {
    k.q[j] = simd::splat(static_cast<float>(q0[j]));
    k.dq[j] = simd::splat(static_cast<float>(dq0[j]));
  }
  vf total = vf{};
  for (int t = 0; t < horizon(); ++t) {
    const float dt = static_cast<float>(config_.dt[t]);
    for (int j = 0; j < kDof; ++j) {
      k.ddq[j] = actions_[index(b, t, j)];
      k.dq[j] = k.dq[j] + k.ddq[j] * dt;
      k.q[j] = k.q[j] + k.dq[j] * dt;
    }
    k.dt = config_.dt[t];
    k.time_left = time_left_[t];
    k.step = t;
    kin_.compute(k);
    for (size_t i = 0; i < terms_.size(); ++i) {
      if (per_term) {
        vf c = vf{};
        terms_[i]->add(k, goals_f_, c);
        (*per_term)[i] = (*per_term)[i] + c;
        total = total + c;
      } else {
        terms_[i]->add(k, goals_f_, total);
      }
    }
  }
  for (int l = 0; l < simd::kLanes; ++l) costs_[static_cast<size_t>(b) * simd::kLanes + l] = total[l];
}

// The group's weights exp(-(cost - m) / beta), m its least cost, and their action sums, in block order,
// the lanes added at the end (by the worker that rolled the group out: its actions stay in that core's
// cache, and only the sums go to the caller's). Weights below 1e-12 (and padding lanes) count as 0: tiny
// floats would be denormal, and slow.
void Mppi::sumGroup(SumGroup& group, Worker& worker) {
  const int n = config_.particles;
  const int H = horizon();
  group.least = std::numeric_limits<double>::infinity();
  for (int p = group.first * simd::kLanes; p < std::min(group.end * simd::kLanes, n); ++p)
    group.least = std::min(group.least, costs_[p]);
  group.z = 0;
  std::vector<simd::vf>& sum = worker.lanes;
  std::fill(sum.begin(), sum.end(), simd::vf{});
  // A group whose every cost overflowed weighs nothing (inf - inf would poison the sums).
  for (int b = group.first; b < group.end && std::isfinite(group.least); ++b) {
    simd::vf w{};
    for (int l = 0; l < simd::kLanes; ++l) {
      const int p = b * simd::kLanes + l;
      const double wp = p < n ? std::exp(-(costs_[p] - group.least) / config_.beta) : 0.0;
      group.z += wp;
      w[l] = wp < 1e-12 ? 0.0f : static_cast<float>(wp);
    }
    const simd::vf* a = &actions_[index(b, 0, 0)];
    for (int i = 0; i < H * kDof; ++i) sum[i] = sum[i] + w * a[i];
  }
  simd::sumLanes(sum.data(), H * kDof, group.sum.data());
}

void Mppi::iterate(const Vec7& q, const Vec7& dq, const MpcGoals& goals) {
  goals_f_.prepare(goals);
  if (config_.resample_noise) drawNoise();  // cheap after the first call: picks from the pool
  const int proposal_slot = 2 + config_.zero_sequences;
  if (proposal_slot < config_.particles && !config_.resample_noise) picks_[proposal_slot] = proposal_slot;
  if (proposal_slot < config_.particles && !proposal_.empty()) picks_[proposal_slot] = -1;  // no noise
  for (int t = 0; t < horizon(); ++t)
    for (int j = 0; j < kDof; ++j) mean_f_[static_cast<size_t>(t) * kDof + j] = static_cast<float>(mean_[t][j]);
  // Blocks are independent and each is computed the same way on any worker, and each group of blocks is
  // weighed and summed by the worker that rolled it out (its actions stay in that core's cache): the split
  // changes no result.
  const int groups = static_cast<int>(groups_.size());
  auto job = [&](int w) {
    Worker& worker = workers_[w];
    const int n = static_cast<int>(workers_.size());
    for (int g = groups * w / n; g < groups * (w + 1) / n; ++g) {
      for (int b = groups_[g].first; b < groups_[g].end; ++b) {
        sampleBlock(b, b == groups_[groups * w / n].first);
        rolloutBlock(b, q, dq, *worker.step);
      }
      sumGroup(groups_[g], worker);
    }
  };
  if (threads_) threads_->run(job);
  else job(0);

  const int n = config_.particles;
  int best = 0;
  for (int p = 1; p < n; ++p)
    if (costs_[p] < costs_[best]) best = p;
  best_cost_ = costs_[best];
  // softmax(-cost / beta) over all particles from the groups' sums: group g's weights are relative to its
  // own least cost m_g, so it counts exp(-(m_g - best) / beta) of its sums.
  const int H = horizon();
  const size_t G = groups_.size();
  std::array<double, kSumGroups> share;
  double z = 0;
  for (size_t g = 0; g < G; ++g) z += groups_[g].z * (share[g] = std::exp(-(groups_[g].least - best_cost_) / config_.beta));
  for (size_t g = 0; g < G; ++g) share[g] /= z;
  const double step = config_.step_size;
  for (int t = 0; t < H; ++t) {
    Vec7 avg = Vec7::Zero();
    for (size_t g = 0; g < G; ++g)
      for (int j = 0; j < kDof; ++j) avg[j] += share[g] * groups_[g].sum[static_cast<size_t>(t) * kDof + j];
    mean_[t] = (1 - step) * mean_[t] + step * avg;
    for (int j = 0; j < kDof; ++j) best_[t][j] = action(best, t, j);
  }
}

double Mppi::referenceCost(int p, const Vec7& q0, const Vec7& dq0, const MpcGoals& goals, std::vector<double>* per_term) const {
  PreparedGoals<double> g;
  g.prepare(goals);
  auto k = std::make_unique<StepKinematics<double>>();
  for (int j = 0; j < kDof; ++j) {
    k->q[j] = q0[j];
    k->dq[j] = dq0[j];
  }
  if (per_term) per_term->assign(terms_.size(), 0.0);
  double total = 0;
  for (int t = 0; t < horizon(); ++t) {
    for (int j = 0; j < kDof; ++j) {
      k->ddq[j] = action(p, t, j);
      k->dq[j] += k->ddq[j] * config_.dt[t];
      k->q[j] += k->dq[j] * config_.dt[t];
    }
    k->dt = config_.dt[t];
    k->time_left = time_left_[t];
    k->step = t;
    kin_.compute(*k);
    for (size_t i = 0; i < terms_.size(); ++i) {
      double c = 0;
      terms_[i]->add(*k, g, c);
      if (per_term) (*per_term)[i] += c;
      total += c;
    }
  }
  return total;
}

}  // namespace handover
