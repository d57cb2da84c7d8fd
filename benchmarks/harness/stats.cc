#include "benchmarks/harness/stats.h"

#include <algorithm>
#include <numeric>

namespace handover {
namespace {

double percentile(const std::vector<double>& sorted, double p) {
  const double pos = p * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Stats summarize(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.count = static_cast<int>(v.size());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  s.median = percentile(v, 0.5);
  s.p95 = percentile(v, 0.95);
  s.max = v.back();
  return s;
}

}  // namespace handover
