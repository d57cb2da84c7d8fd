#include "controller/learned/mlp_lanes.h"

#include <algorithm>
#include <cstring>

namespace handover {

using simd::kLanes;
using simd::vf;

MlpLanes::MlpLanes(const Mlp& net) {
  const std::vector<Mlp::Layer>& layers = net.layers();
  for (size_t k = 0; k < layers.size(); ++k) {
    Mlp::Matrix W = layers[k].W;
    Mlp::Vector b = layers[k].b;
    if (k == 0) {  // (x - mean) / std folded in
      for (Eigen::Index i = 0; i < W.cols(); ++i) W.col(i) /= net.inputStd()[i];
      b -= W * net.inputMean();
    }
    if (k + 1 == layers.size()) {  // y * out_std + out_mean folded in
      W *= net.outputStd();
      b = b * net.outputStd() + Mlp::Vector::Constant(b.size(), net.outputMean());
    }
    Layer l;
    l.in = static_cast<int>(W.cols());
    l.out = static_cast<int>(W.rows());
    for (int o = 0; o < l.out; ++o)
      for (int i = 0; i < l.in; ++i) l.W.push_back(W(o, i));
    l.b.assign(b.data(), b.data() + b.size());
    widest_ = std::max({widest_, l.in, l.out});
    layers_.push_back(std::move(l));
  }
}

void MlpLanes::forward(const Mlp::Matrix& x, std::vector<double>& out) const {
  const int n = static_cast<int>(x.cols());
  out.resize(n);
  a_.resize(widest_);
  z_.resize(widest_);
  for (int start = 0; start < n; start += kLanes) {
    const int lanes = std::min(kLanes, n - start);
    // Lanes through memory, not one by one in a register (simd.h: seen miscompiled at -O3).
    alignas(64) float buf[kLanes];
    for (int i = 0; i < inputs(); ++i) {
      for (int s = 0; s < kLanes; ++s) buf[s] = s < lanes ? x(i, start + s) : 0.0f;
      std::memcpy(&a_[i], buf, sizeof(vf));
    }
    for (size_t k = 0; k < layers_.size(); ++k) {
      const Layer& l = layers_[k];
      const bool relu = k + 1 < layers_.size();
      int o = 0;
      for (; o + 8 <= l.out; o += 8) {
        vf acc[8];
        for (int u = 0; u < 8; ++u) acc[u] = simd::splat(l.b[o + u]);
        const float* w = l.W.data() + static_cast<size_t>(o) * l.in;
        for (int i = 0; i < l.in; ++i) {
          const vf xi = a_[i];
#pragma GCC unroll 8
          for (int u = 0; u < 8; ++u) acc[u] += w[u * l.in + i] * xi;
        }
        for (int u = 0; u < 8; ++u) z_[o + u] = relu ? simd::vmax(acc[u], vf{}) : acc[u];
      }
      for (; o < l.out; ++o) {
        vf acc = simd::splat(l.b[o]);
        const float* w = l.W.data() + static_cast<size_t>(o) * l.in;
        for (int i = 0; i < l.in; ++i) acc += w[i] * a_[i];
        z_[o] = relu ? simd::vmax(acc, vf{}) : acc;
      }
      std::swap(a_, z_);
    }
    std::memcpy(buf, &a_[0], sizeof(vf));
    for (int s = 0; s < lanes; ++s) out[start + s] = buf[s];
  }
}

}  // namespace handover
