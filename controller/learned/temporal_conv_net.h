#pragma once
// The paper's contact detector network: each time step encoded by kernel-1 convolutions, convolutions
// over the history, then kernel-1 layers to one logit; ReLU after every layer but the last (batch
// normalization is folded into the convolution it follows when the trainer exports the weights). Its file,
// written by handover-train, is a text header and the raw weights:
//   handover-tcn 1
//   kind contact                 # what it was trained for; the loader checks it
//   window 5                     # time steps in
//   period_s 0.01                # between them, robot time
//   signals 20
//   input_mean ... / input_std ...      # per signal
//   layer pointwise 20 256       # kernel 1: in, out
//   layer temporal 3 512 512     # kernel over time, in, out (valid: the history shortens by kernel - 1)
//   weights                      # float32 little-endian: per layer W (out x kernel*in, column j*in + c is
//                                # input channel c at kernel tap j), then b
// The layers must leave one time step with one channel. A missing, truncated or malformed file, a wrong
// shape or a non-finite weight is an InputError naming it.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace handover {

class TemporalConvNet {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::VectorXf;

  struct Layer {
    int kernel = 1;  // 1: pointwise
    Matrix W;        // out x kernel*in
    Vector b;
    int inputs() const { return static_cast<int>(W.cols()) / kernel; }
  };

  TemporalConvNet() = default;
  // Throws InputError("network", ...) for shapes that do not chain or end in one step and one channel.
  TemporalConvNet(std::string kind, int window, double period_s, std::vector<Layer> layers, Vector input_mean,
                  Vector input_std);

  static TemporalConvNet load(const std::string& path, const std::string& expected_kind);
  void save(const std::string& path) const;  // whole or not at all (write_file.h)

  const std::string& kind() const { return kind_; }
  int window() const { return window_; }
  double period() const { return period_; }
  int signals() const { return static_cast<int>(input_mean_.size()); }
  const std::vector<Layer>& layers() const { return layers_; }
  const Vector& inputMean() const { return input_mean_; }
  const Vector& inputStd() const { return input_std_; }
  size_t weightCount() const;

  // Logits of the windows in the columns of `x` (window*signals x batch; step s's signals at rows
  // s*signals...). `work` holds activations between calls: a batch of the same size allocates nothing.
  void forward(const Matrix& x, Vector& logits, std::vector<Matrix>& work) const;

 private:
  std::string kind_;
  int window_ = 0;
  double period_ = 0;
  std::vector<Layer> layers_;
  Vector input_mean_, input_std_;
};

}  // namespace handover
