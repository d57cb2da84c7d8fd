#include "controller/mpc/mppi.h"

#include <algorithm>
#include <cmath>
#include <random>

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
  noise_.assign(static_cast<size_t>(blocks_) * H * kDof, simd::vf{});
  rng_.seed(config.seed);
  drawNoise();
  actions_ = noise_;
  costs_.assign(static_cast<size_t>(blocks_) * simd::kLanes, 0.0);
  weights_ = costs_;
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
  for (int p = 2 + config_.zero_sequences; p < config_.particles; ++p) {
    const int s = config_.resample_noise ? pick(rng_) : p;
    for (int j = 0; j < kDof; ++j) {
      const float* curve = &pool_[(static_cast<size_t>(s) * kDof + j) * H];
      for (int t = 0; t < H; ++t) noise_[index(p / simd::kLanes, t, j)][p % simd::kLanes] = curve[t];
    }
  }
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

void Mppi::sampleActions() {
  const int H = horizon();
  if (config_.resample_noise) drawNoise();  // cheap: picks from the pool
  for (int b = 0; b < blocks_; ++b)
    for (int t = 0; t < H; ++t)
      for (int j = 0; j < kDof; ++j) {
        const float lim = static_cast<float>(acc_limit_[j]);
        simd::vf a = static_cast<float>(mean_[t][j]) + noise_[index(b, t, j)];
        actions_[index(b, t, j)] = simd::vmin(simd::vmax(a, simd::splat(-lim)), simd::splat(lim));
      }
  for (int t = 0; t < H; ++t)
    for (int j = 0; j < kDof; ++j) {
      actions_[index(0, t, j)][1 % simd::kLanes] = static_cast<float>(std::clamp(best_[t][j], -acc_limit_[j], acc_limit_[j]));
      for (int p = 2; p < 2 + config_.zero_sequences; ++p) actions_[index(p / simd::kLanes, t, j)][p % simd::kLanes] = 0.0f;
    }
}

void Mppi::rolloutBlock(int b, const Vec7& q0, const Vec7& dq0, std::vector<simd::vf>* per_term) {
  using simd::vf;
  StepKinematics<vf>& k = step_;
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
  sampleActions();
  for (int b = 0; b < blocks_; ++b) rolloutBlock(b, q, dq);

  const int n = config_.particles;
  int best = 0;
  for (int p = 1; p < n; ++p)
    if (costs_[p] < costs_[best]) best = p;
  best_cost_ = costs_[best];
  double sum = 0;
  for (int p = 0; p < n; ++p) sum += weights_[p] = std::exp(-(costs_[p] - best_cost_) / config_.beta);
  const double step = config_.step_size;
  for (int t = 0; t < horizon(); ++t) {
    Vec7 avg = Vec7::Zero();
    for (int p = 0; p < n; ++p) {
      const double w = weights_[p] / sum;
      if (w < 1e-12) continue;
      for (int j = 0; j < kDof; ++j) avg[j] += w * action(p, t, j);
    }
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
