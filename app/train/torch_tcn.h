#pragma once
// The paper's contact detector network in libtorch, for training only (handover-train): kernel-1
// convolutions encode each step, convolutions over the history (batch normalization, ReLU) shorten it to
// one step, kernel-1 layers with dropout give one logit; binary cross-entropy. Exported to the project's
// format (controller/learned/temporal_conv_net.h) with batch normalization folded in.
#include <cstdint>
#include <functional>
#include <vector>

#include "controller/learned/temporal_conv_net.h"

namespace handover {

struct TcnShape {
  std::vector<int> encoder{256, 512};  // the paper's: 20-256, 256-512
  int temporal_channels = 512;
  std::vector<int> temporal_kernels{3, 3};  // over a window of 5: 5 -> 3 -> 1 steps
  std::vector<int> head{256};               // 512-256, then 256-1
  double dropout = 0.3;
};

struct TcnTraining {
  TcnShape shape;
  int epochs = 30;
  int batch = 256;
  double learning_rate = 1e-3;
  std::uint64_t seed = 1;
};

// Windows in columns (window*20 x samples, as TemporalConvNet::forward takes them). Inputs standardized
// per signal with the training set's statistics, which the network carries. Deterministic for a seed on
// one thread. `progress(epoch, train_loss, validation_loss)`. The weights of the epoch with the lowest
// validation loss are returned (`kept_epoch`: which). `check`: the returned module's own logits for these
// windows, to compare the export with.
struct TcnCheck {
  const TemporalConvNet::Matrix* x = nullptr;
  std::vector<float> logits;
};
TemporalConvNet trainTcn(const TemporalConvNet::Matrix& x_train, const std::vector<float>& y_train,
                         const TemporalConvNet::Matrix& x_val, const std::vector<float>& y_val, int window,
                         double period_s, const TcnTraining& options,
                         const std::function<void(int, double, double)>& progress = {}, TcnCheck* check = nullptr,
                         int* kept_epoch = nullptr);

}  // namespace handover
