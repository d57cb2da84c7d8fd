#pragma once
// The MLP's fast path: samples in float SIMD lanes (simd.h), every weight broadcast against a lane
// vector of one input over kLanes samples, eight output units at a time. The input standardization is
// folded into the first layer and the output scale into the last. Checked against Mlp::forward (Eigen).
#include <vector>

#include "controller/common/simd.h"
#include "controller/learned/mlp.h"

namespace handover {

class MlpLanes {
 public:
  explicit MlpLanes(const Mlp& net);
  // Outputs of the n samples in the columns of `x` (inputs x n, column-major), in the label's units.
  // Allocation-free after the first call with as many samples.
  void forward(const Mlp::Matrix& x, std::vector<double>& out) const;
  int inputs() const { return layers_.empty() ? 0 : layers_.front().in; }

 private:
  struct Layer {
    int in = 0, out = 0;
    std::vector<float> W;  // out x in, row-major
    std::vector<float> b;
  };
  std::vector<Layer> layers_;
  int widest_ = 0;
  mutable std::vector<simd::vf> a_, z_;  // one block's activations, unit-major
};

}  // namespace handover
