#pragma once
// A small dense network, as the paper's learned models are: float layers, ReLU between them, a linear
// output; inputs standardized and the output scaled back by statistics stored with the weights. Its file
// (written by the trainer, handover-train) is a text header and the raw weights:
//   handover-mlp 1
//   kind reachability            # what it was trained for; the loader checks it
//   encoding rot6d               # how its inputs are made (pose_features.h)
//   layers 9 64 64 64 64 64 1
//   input_mean ... / input_std ... / output_mean m / output_std s
//   weights                      # then, float32 little-endian: each layer's W (out x in, row-major), b
// A missing, truncated or malformed file, a wrong shape or a non-finite weight is an InputError naming it.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace handover {

class Mlp {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::VectorXf;

  struct Layer {
    Matrix W;  // out x in
    Vector b;
  };

  Mlp() = default;
  Mlp(std::string kind, std::string encoding, std::vector<Layer> layers, Vector input_mean, Vector input_std,
      float output_mean, float output_std);

  static Mlp load(const std::string& path, const std::string& expected_kind);
  void save(const std::string& path) const;  // whole or not at all (write_file.h)

  int inputs() const { return static_cast<int>(input_mean_.size()); }
  const std::string& kind() const { return kind_; }
  const std::string& encoding() const { return encoding_; }
  const std::vector<Layer>& layers() const { return layers_; }
  const Vector& inputMean() const { return input_mean_; }
  const Vector& inputStd() const { return input_std_; }
  float outputMean() const { return output_mean_; }
  float outputStd() const { return output_std_; }

  // Outputs for the columns of `x` (inputs x batch), in the label's units. `work` holds the activations
  // between calls, so a batch of the same size allocates nothing.
  void forward(const Matrix& x, Vector& out, std::vector<Matrix>& work) const;

 private:
  std::string kind_, encoding_;
  std::vector<Layer> layers_;
  Vector input_mean_, input_std_;
  float output_mean_ = 0, output_std_ = 1;
};

}  // namespace handover
