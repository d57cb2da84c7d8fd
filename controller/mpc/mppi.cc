#include "controller/mpc/mppi.h"

#include <algorithm>
#include <cmath>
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

Mppi::Mppi(const KinematicChain& chain, const CollisionModel& collision, const MppiConfig& config, const YamlReader* costs)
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
    w.noise.assign(static_cast<size_t>(H) * kDof, simd::vf{});
  }
  if (config.threads > 1) threads_ = std::make_unique<WorkerPool>(config.threads);
  rng_.seed(config.seed);
  drawNoise();
  actions_.assign(static_cast<size_t>(blocks_) * H * kDof, simd::vf{});
  costs_.assign(static_cast<size_t>(blocks_) * simd::kLanes, 0.0);
  weights_ = costs_;
  weighted_sum_.assign(static_cast<size_t>(H) * kDof, simd::vf{});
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
        for (int t = 0; t < H; ++t) pool_[(static_cast<size_t>(s) * kDof + j) * H + t] = static_cast<float>(curve[t]);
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

void Mppi::shift() {
  std::rotate(mean_.begin(), mean_.begin() + 1, mean_.end());
  mean_.back() = mean_[mean_.size() - 2];
  std::rotate(best_.begin(), best_.begin() + 1, best_.end());
  best_.back() = best_[best_.size() - 2];
}

// Block `b`'s action sequences: mean + its particles' pool noise, clamped (particle 1: the previous best;
// the zero sequences: zero). The noise is gathered lane by lane into `noise` (L1-sized scratch) first:
// the pool outgrows the L2 cache and is read at random, so a few sequences ahead are prefetched.
void Mppi::sampleBlock(int b, std::vector<simd::vf>& noise) {
  using simd::kLanes;
  const int H = horizon();
  const size_t sequence = static_cast<size_t>(kDof) * H;
  simd::lane_float* out = reinterpret_cast<simd::lane_float*>(noise.data());
  auto prefetch = [&](int p) {
    if (p >= config_.particles || picks_[p] < 0) return;
    const char* at = reinterpret_cast<const char*>(&pool_[picks_[p] * sequence]);
    for (size_t i = 0; i < sequence * sizeof(float); i += 64) __builtin_prefetch(at + i);
  };
  constexpr int kAhead = 4;
  for (int l = 0; l < std::min(kAhead, kLanes); ++l) prefetch(b * kLanes + l);
  for (int l = 0; l < kLanes; ++l) {
    const int p = b * kLanes + l;
    prefetch(p + kAhead);
    if (p >= config_.particles || picks_[p] < 0) {
      for (size_t i = 0; i < sequence; ++i) out[i * kLanes + l] = 0.0f;
      continue;
    }
    const float* curve = &pool_[picks_[p] * sequence];  // [joint][step]
    for (int j = 0; j < kDof; ++j)
      for (int t = 0; t < H; ++t) out[(static_cast<size_t>(t) * kDof + j) * kLanes + l] = curve[j * H + t];
  }
  simd::vf* actions = &actions_[index(b, 0, 0)];
  for (int t = 0; t < H; ++t)
    for (int j = 0; j < kDof; ++j) {
      const float lim = static_cast<float>(acc_limit_[j]);
      const simd::vf a = static_cast<float>(mean_[t][j]) + noise[static_cast<size_t>(t) * kDof + j];
      actions[t * kDof + j] = simd::vmin(simd::vmax(a, simd::splat(-lim)), simd::splat(lim));
    }
  simd::lane_float* lanes = reinterpret_cast<simd::lane_float*>(actions);
  for (int p = std::max(b * kLanes, 1); p < std::min((b + 1) * kLanes, 2 + config_.zero_sequences); ++p)
    for (int t = 0; t < H; ++t)
      for (int j = 0; j < kDof; ++j)
        lanes[(t * kDof + j) * kLanes + p % kLanes] =
            p == 1 ? static_cast<float>(std::clamp(best_[t][j], -acc_limit_[j], acc_limit_[j])) : 0.0f;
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

void Mppi::iterate(const Vec7& q, const Vec7& dq, const MpcGoals& goals) {
  goals_f_.prepare(goals);
  if (config_.resample_noise) drawNoise();  // cheap after the first call: picks from the pool
  // Blocks are independent and each is computed the same way on any worker: the split changes no result.
  auto job = [&](int w) {
    Worker& worker = workers_[w];
    const int n = static_cast<int>(workers_.size());
    for (int b = blocks_ * w / n; b < blocks_ * (w + 1) / n; ++b) {
      sampleBlock(b, worker.noise);
      rolloutBlock(b, q, dq, *worker.step);
    }
  };
  if (threads_) threads_->run(job);
  else job(0);

  const int n = config_.particles;
  int best = 0;
  for (int p = 1; p < n; ++p)
    if (costs_[p] < costs_[best]) best = p;
  best_cost_ = costs_[best];
  double sum = 0;
  for (int p = 0; p < n; ++p) sum += weights_[p] = std::exp(-(costs_[p] - best_cost_) / config_.beta);
  // The weighted mean in lanes, in memory order: weights normalised in double, accumulated in float.
  // Weights below 1e-12 (and padding lanes) count as 0: tiny floats would be denormal, and slow.
  const int H = horizon();
  std::fill(weighted_sum_.begin(), weighted_sum_.end(), simd::vf{});
  for (int b = 0; b < blocks_; ++b) {
    simd::vf w{};
    for (int l = 0; l < simd::kLanes; ++l) {
      const int p = b * simd::kLanes + l;
      const double wp = p < n ? weights_[p] / sum : 0.0;
      w[l] = wp < 1e-12 ? 0.0f : static_cast<float>(wp);
    }
    const simd::vf* a = &actions_[index(b, 0, 0)];
    for (int i = 0; i < H * kDof; ++i) weighted_sum_[i] = weighted_sum_[i] + w * a[i];
  }
  const double step = config_.step_size;
  for (int t = 0; t < H; ++t) {
    Vec7 avg;
    for (int j = 0; j < kDof; ++j) avg[j] = simd::sum(weighted_sum_[static_cast<size_t>(t) * kDof + j]);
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
