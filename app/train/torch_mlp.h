#pragma once
// The learned models' networks in libtorch, for training only (handover-train): the project runs them
// with its own code (controller/learned/mlp.h), and these convert between the two.
#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "controller/learned/mlp.h"

namespace handover {

struct MlpTraining {
  std::vector<int> hidden{64, 64, 64, 64, 64};  // the paper's five layers of 64
  int epochs = 200;
  int batch = 256;
  double learning_rate = 1e-3;
  std::uint64_t seed = 1;
};

// Rows are samples. Inputs and the label are standardized with the training set's statistics, which the
// returned network carries. Deterministic for a seed on one thread (torch::set_num_threads(1)).
// `progress(epoch, train_loss, validation_loss)` after every epoch (losses on standardized labels).
// `check`: the trained torch module's own outputs for these inputs (columns), in the label's units, to
// check the exported network against (the export, not just the arithmetic).
struct TorchCheck {
  const Mlp::Matrix* x = nullptr;
  std::vector<float> outputs;
};
Mlp trainMlp(const std::string& kind, const std::string& encoding, const Mlp::Matrix& x_train, const Mlp::Vector& y_train,
             const Mlp::Matrix& x_val, const Mlp::Vector& y_val, const MlpTraining& options,
             const std::function<void(int, double, double)>& progress = {}, TorchCheck* check = nullptr);

// The same network as a torch module taking raw (unstandardized) inputs, rows as samples; for checking
// the project's inference against libtorch's.
std::vector<float> torchOutputs(const Mlp& net, const Mlp::Matrix& x_columns);

}  // namespace handover
