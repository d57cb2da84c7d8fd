#include "app/train/torch_tcn.h"

#include "app/train/epoch.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace handover {
namespace {

using Matrix = TemporalConvNet::Matrix;

struct TcnImpl : torch::nn::Module {
  std::vector<torch::nn::Conv1d> encoder, temporal, head;
  std::vector<torch::nn::BatchNorm1d> norms;
  torch::nn::Dropout dropout{nullptr};

  TcnImpl(int signals, const TcnShape& s) {
    int in = signals;
    auto conv = [&](int out, int kernel, const std::string& name) {
      auto c = register_module(name, torch::nn::Conv1d(torch::nn::Conv1dOptions(in, out, kernel)));
      in = out;
      return c;
    };
    for (size_t i = 0; i < s.encoder.size(); ++i) encoder.push_back(conv(s.encoder[i], 1, "encoder" + std::to_string(i)));
    for (size_t i = 0; i < s.temporal_kernels.size(); ++i) {
      temporal.push_back(conv(s.temporal_channels, s.temporal_kernels[i], "temporal" + std::to_string(i)));
      norms.push_back(register_module("norm" + std::to_string(i), torch::nn::BatchNorm1d(s.temporal_channels)));
    }
    for (size_t i = 0; i < s.head.size(); ++i) head.push_back(conv(s.head[i], 1, "head" + std::to_string(i)));
    head.push_back(conv(1, 1, "out"));
    dropout = register_module("dropout", torch::nn::Dropout(s.dropout));
  }

  // x: batch x signals x steps -> batch logits.
  torch::Tensor forward(torch::Tensor x) {
    for (auto& c : encoder) x = torch::relu(c->forward(x));
    for (size_t i = 0; i < temporal.size(); ++i) x = torch::relu(norms[i]->forward(temporal[i]->forward(x)));
    for (size_t i = 0; i + 1 < head.size(); ++i) x = dropout->forward(torch::relu(head[i]->forward(x)));
    return head.back()->forward(x).reshape({x.size(0)});
  }
};
TORCH_MODULE(Tcn);

// Standardized windows (columns, step-major) as a batch x signals x steps tensor.
torch::Tensor windows(const Matrix& x, const Eigen::VectorXf& mean, const Eigen::VectorXf& stdv, int steps) {
  const int signals = static_cast<int>(mean.size());
  Matrix s(x.rows(), x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (int t = 0; t < steps; ++t)
      s.col(i).segment(t * signals, signals) = ((x.col(i).segment(t * signals, signals) - mean).array() / stdv.array()).matrix();
  // Column-major (steps*signals) x n is the memory of n x steps x signals.
  return torch::from_blob(s.data(), {x.cols(), steps, signals}, torch::kFloat32).clone().permute({0, 2, 1}).contiguous();
}

TemporalConvNet::Layer exported(const torch::nn::Conv1d& c, const torch::nn::BatchNorm1d* norm) {
  torch::Tensor w = c->weight.detach().clone(), b = c->bias.detach().clone();  // out x in x kernel
  if (norm) {
    const torch::Tensor scale = (*norm)->weight.detach() / torch::sqrt((*norm)->running_var + (*norm)->options.eps());
    w = w * scale.reshape({-1, 1, 1});
    b = (b - (*norm)->running_mean) * scale + (*norm)->bias.detach();
  }
  const int out = static_cast<int>(w.size(0)), in = static_cast<int>(w.size(1)), kernel = static_cast<int>(w.size(2));
  // Column j*in + c: input channel c at tap j, i.e. out x kernel x in.
  const torch::Tensor taps = w.permute({0, 2, 1}).contiguous();
  TemporalConvNet::Layer l;
  l.kernel = kernel;
  l.W = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(taps.data_ptr<float>(), out, kernel * in);
  const torch::Tensor bc = b.contiguous();
  l.b = Eigen::Map<const Eigen::VectorXf>(bc.data_ptr<float>(), out);
  return l;
}

}  // namespace

TemporalConvNet trainTcn(const Matrix& x_train, const std::vector<float>& y_train, const Matrix& x_val,
                         const std::vector<float>& y_val, int window, double period_s, const TcnTraining& o,
                         const std::function<void(int, double, double)>& progress, TcnCheck* check, int* kept_epoch) {
  torch::manual_seed(o.seed);
  const int signals = static_cast<int>(x_train.rows()) / window;
  // Per-signal statistics over every step of every training window.
  const Eigen::Map<const Matrix> steps(x_train.data(), signals, x_train.cols() * window);
  const Eigen::VectorXf mean = steps.rowwise().mean();
  Eigen::VectorXf stdv = ((steps.colwise() - mean).array().square().rowwise().mean()).sqrt().matrix();
  for (int i = 0; i < signals; ++i) stdv[i] = std::max(stdv[i], 1e-6f);
  const torch::Tensor X = windows(x_train, mean, stdv, window), Xv = windows(x_val, mean, stdv, window);
  const torch::Tensor Y = torch::from_blob(const_cast<float*>(y_train.data()), {static_cast<int64_t>(y_train.size())}).clone();
  const torch::Tensor Yv = torch::from_blob(const_cast<float*>(y_val.data()), {static_cast<int64_t>(y_val.size())}).clone();

  Tcn net(signals, o.shape);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(o.learning_rate));
  std::mt19937_64 rng(o.seed);
  std::vector<int64_t> order(X.size(0));
  std::iota(order.begin(), order.end(), 0);
  double best_val = INFINITY;
  int best_epoch = -1;
  std::vector<torch::Tensor> best;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    net->train();
    // Batch normalization needs two samples in a batch.
    const double loss = trainEpoch(order, rng, o.batch, 2, [&](const torch::Tensor& idx) {
      adam.zero_grad();
      const torch::Tensor l = torch::binary_cross_entropy_with_logits(net->forward(X.index_select(0, idx)), Y.index_select(0, idx));
      l.backward();
      adam.step();
      return l.item<double>();
    });
    torch::NoGradGuard no_grad;
    net->eval();
    const double val = Xv.size(0) ? torch::binary_cross_entropy_with_logits(net->forward(Xv), Yv).item<double>() : NAN;
    if (progress) progress(epoch, loss, val);
    // Early stopping: the epoch with the lowest validation loss is kept (trials differ more than a
    // trial's windows do, and the network learns the training trials long after it stops generalizing).
    if (!(val >= best_val)) {
      best_val = val;
      best_epoch = epoch;
      best.clear();
      for (const torch::Tensor& t : net->parameters()) best.push_back(t.detach().clone());
      for (const torch::Tensor& t : net->buffers()) best.push_back(t.detach().clone());
    }
  }
  net->eval();
  torch::NoGradGuard no_grad;
  if (!best.empty()) {
    size_t k = 0;
    for (torch::Tensor& t : net->parameters()) t.copy_(best[k++]);
    for (torch::Tensor& t : net->buffers()) t.copy_(best[k++]);
  }
  if (kept_epoch) *kept_epoch = best_epoch;
  if (check && check->x) {
    const torch::Tensor out = net->forward(windows(*check->x, mean, stdv, window)).contiguous();
    check->logits.assign(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
  }
  std::vector<TemporalConvNet::Layer> layers;
  for (auto& c : net->encoder) layers.push_back(exported(c, nullptr));
  for (size_t i = 0; i < net->temporal.size(); ++i) layers.push_back(exported(net->temporal[i], &net->norms[i]));
  for (auto& c : net->head) layers.push_back(exported(c, nullptr));
  return TemporalConvNet("contact", window, period_s, std::move(layers), mean, stdv);
}

}  // namespace handover
