#include "benchmarks/harness/rank_metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace handover {
namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[order[k]] = (i + j) / 2.0;
    i = j + 1;
  }
  return r;
}

}  // namespace

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("spearman: the two lists differ in length");
  if (a.size() < 2) return NAN;
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / ra.size(), mb = std::accumulate(rb.begin(), rb.end(), 0.0) / rb.size();
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

TopOneAgreement topOneAgreement(const std::vector<std::string>& group, const std::vector<double>& model,
                                const std::vector<double>& reference, double tolerance) {
  std::map<std::string, std::vector<size_t>> members;
  for (size_t i = 0; i < group.size(); ++i)
    if (!group[i].empty()) members[group[i]].push_back(i);
  TopOneAgreement t;
  for (const auto& [name, idx] : members) {
    size_t best_model = idx[0], best_ref = idx[0];
    for (size_t i : idx) {
      if (model[i] > model[best_model]) best_model = i;
      if (reference[i] > reference[best_ref]) best_ref = i;
    }
    ++t.groups;
    t.agreed += reference[best_model] >= reference[best_ref] - tolerance;
  }
  return t;
}

}  // namespace handover
