#include "benchmarks/harness/contact_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace handover {

double auroc(const std::vector<bool>& labels, const std::vector<double>& scores) {
  // Mann-Whitney: the mean rank of the positives among all, ties given their mean rank.
  const size_t n = labels.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  double positive_ranks = 0;
  size_t positives = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) ++j;
    const double rank = 0.5 * (i + 1 + j);  // mean of ranks i+1 .. j
    for (size_t k = i; k < j; ++k)
      if (labels[order[k]]) {
        positive_ranks += rank;
        ++positives;
      }
    i = j;
  }
  const size_t negatives = n - positives;
  if (positives == 0 || negatives == 0) return NAN;
  return (positive_ranks - 0.5 * positives * (positives + 1)) / (double(positives) * negatives);
}

double BinaryCounts::accuracy() const { return total() ? double(tp + tn) / total() : NAN; }
double BinaryCounts::allNegativeAccuracy() const { return total() ? double(tn + fp) / total() : NAN; }
double BinaryCounts::precision() const { return tp + fp ? double(tp) / (tp + fp) : NAN; }
double BinaryCounts::recall() const { return tp + fn ? double(tp) / (tp + fn) : NAN; }
double BinaryCounts::f1() const { return 2 * tp + fp + fn ? 2.0 * tp / (2 * tp + fp + fn) : NAN; }

BinaryCounts countAt(const std::vector<bool>& labels, const std::vector<double>& scores, double threshold) {
  BinaryCounts c;
  for (size_t i = 0; i < labels.size(); ++i) {
    const bool fires = scores[i] >= threshold;
    if (labels[i]) fires ? ++c.tp : ++c.fn;
    else fires ? ++c.fp : ++c.tn;
  }
  return c;
}

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - lo) * (v[hi] - v[lo]);
}
}  // namespace

LatencySummary summarizeLatency(const std::vector<TrialFiring>& trials) {
  LatencySummary s;
  std::vector<double> delays;
  for (const TrialFiring& t : trials) {
    if (t.onset >= 0) ++s.contacts;
    if (t.fired >= 0 && (t.onset < 0 || t.fired < t.onset - 1e-9)) ++s.false_alarms;
    else if (t.onset >= 0 && t.fired >= 0) {
      ++s.detected;
      delays.push_back(1000 * (t.fired - t.onset));
    } else if (t.onset >= 0) ++s.misses;
    else ++s.quiet;
  }
  s.median_ms = quantile(delays, 0.5);
  s.p95_ms = quantile(delays, 0.95);
  return s;
}

}  // namespace handover
