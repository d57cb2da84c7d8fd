#include "benchmarks/harness/bootstrap.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace handover {
namespace {

SuiteFigures pool(const std::vector<ConfigurationSample>& c, const std::vector<int>& draw) {
  int episodes = 0, successes = 0, approach_n = 0, total_n = 0;
  double approach = 0, total = 0;
  for (int i : draw) {
    episodes += c[i].episodes;
    successes += c[i].successes;
    for (double v : c[i].approach_s) approach += v;
    for (double v : c[i].total_s) total += v;
    approach_n += static_cast<int>(c[i].approach_s.size());
    total_n += static_cast<int>(c[i].total_s.size());  // fewer where a success has no total time
  }
  SuiteFigures p;
  if (episodes > 0) p.success_rate = static_cast<double>(successes) / episodes;
  if (approach_n > 0) p.approach_mean_s = approach / approach_n;
  if (total_n > 0) p.total_mean_s = total / total_n;
  return p;
}

// The 2.5th and 97.5th percentiles of the finite values.
Interval percentiles(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double p) {
    const double pos = p * (v.size() - 1);
    const size_t lo = static_cast<size_t>(pos), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - lo) * (v[hi] - v[lo]);
  };
  return {at(0.025), at(0.975)};
}

SuiteIntervals run(const std::vector<ConfigurationSample>& a, const std::vector<ConfigurationSample>* b,
                   std::uint64_t seed, int resamples) {
  if (b && b->size() != a.size()) throw std::invalid_argument("bootstrapDifference: the methods hold different configurations");
  if (a.empty() || resamples < 1) return {};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(a.size()) - 1);
  std::vector<int> draw(a.size());
  std::vector<double> rate, approach, total;
  for (int r = 0; r < resamples; ++r) {
    for (int& i : draw) i = pick(rng);
    SuiteFigures p = pool(a, draw);
    if (b) {
      const SuiteFigures q = pool(*b, draw);
      p = {p.success_rate - q.success_rate, p.approach_mean_s - q.approach_mean_s, p.total_mean_s - q.total_mean_s};
    }
    rate.push_back(p.success_rate);
    approach.push_back(p.approach_mean_s);
    total.push_back(p.total_mean_s);
  }
  return {percentiles(rate), percentiles(approach), percentiles(total)};
}

}  // namespace

SuiteFigures pooledFigures(const std::vector<ConfigurationSample>& configurations) {
  std::vector<int> all(configurations.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return pool(configurations, all);
}

SuiteIntervals bootstrapIntervals(const std::vector<ConfigurationSample>& configurations, std::uint64_t seed, int resamples) {
  return run(configurations, nullptr, seed, resamples);
}

SuiteIntervals bootstrapDifference(const std::vector<ConfigurationSample>& a, const std::vector<ConfigurationSample>& b,
                                   std::uint64_t seed, int resamples) {
  return run(a, &b, seed, resamples);
}

}  // namespace handover
