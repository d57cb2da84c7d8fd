#pragma once
// One training epoch's minibatches in a fresh seeded order of the samples.
#include <torch/torch.h>

#include <algorithm>
#include <functional>
#include <random>
#include <vector>

namespace handover {

// `step(indices)` trains on one batch and returns its mean loss; batches smaller than `min_batch` (the
// last one) are skipped. Returns the epoch's loss, weighted by batch size.
inline double trainEpoch(std::vector<int64_t>& order, std::mt19937_64& rng, int batch, int min_batch,
                         const std::function<double(const torch::Tensor&)>& step) {
  std::shuffle(order.begin(), order.end(), rng);
  const torch::Tensor perm = torch::from_blob(order.data(), {static_cast<int64_t>(order.size())}, torch::kInt64);
  const int64_t n = static_cast<int64_t>(order.size());
  double loss_sum = 0;
  int64_t seen = 0;
  for (int64_t start = 0; start < n; start += batch) {
    const torch::Tensor idx = perm.slice(0, start, std::min<int64_t>(start + batch, n));
    if (idx.size(0) < min_batch) continue;
    loss_sum += step(idx) * idx.size(0);
    seen += idx.size(0);
  }
  return loss_sum / std::max<int64_t>(1, seen);
}

}  // namespace handover
