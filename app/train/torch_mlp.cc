#include "app/train/torch_mlp.h"

#include "app/train/epoch.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace handover {
namespace {

torch::nn::Sequential build(int inputs, const std::vector<int>& hidden) {
  torch::nn::Sequential net;
  int in = inputs;
  for (int h : hidden) {
    net->push_back(torch::nn::Linear(in, h));
    net->push_back(torch::nn::ReLU());
    in = h;
  }
  net->push_back(torch::nn::Linear(in, 1));
  return net;
}

// Rows of a column-major Eigen matrix (features x samples) as a samples x features tensor.
torch::Tensor rows(const Mlp::Matrix& columns) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor> c = columns;
  // Column-major features x samples has the memory of row-major samples x features.
  return torch::from_blob(const_cast<float*>(c.data()), {c.cols(), c.rows()}, torch::kFloat32).clone();
}

std::vector<Mlp::Layer> layersOf(torch::nn::Sequential& net) {
  std::vector<Mlp::Layer> layers;
  for (auto& m : net->modules(false)) {
    auto* linear = m->as<torch::nn::Linear>();
    if (!linear) continue;
    const torch::Tensor W = linear->weight.detach().contiguous(), b = linear->bias.detach().contiguous();
    Mlp::Layer l;
    l.W = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(W.data_ptr<float>(), W.size(0), W.size(1));
    l.b = Eigen::Map<const Mlp::Vector>(b.data_ptr<float>(), b.size(0));
    layers.push_back(std::move(l));
  }
  return layers;
}

}  // namespace

Mlp trainMlp(const std::string& kind, const std::string& encoding, const Mlp::Matrix& x_train, const Mlp::Vector& y_train,
             const Mlp::Matrix& x_val, const Mlp::Vector& y_val, const MlpTraining& o,
             const std::function<void(int, double, double)>& progress, TorchCheck* check) {
  torch::manual_seed(o.seed);
  const Mlp::Vector mean = x_train.rowwise().mean();
  Mlp::Vector stdv = ((x_train.colwise() - mean).array().square().rowwise().mean()).sqrt().matrix();
  for (int i = 0; i < stdv.size(); ++i) stdv[i] = std::max(stdv[i], 1e-6f);
  const float y_mean = y_train.mean();
  const float y_std = std::max(1e-6f, std::sqrt((y_train.array() - y_mean).square().mean()));
  auto standard = [&](const Mlp::Matrix& x) { return rows(((x.colwise() - mean).array().colwise() / stdv.array()).matrix()); };
  const torch::Tensor X = standard(x_train), Xv = standard(x_val);
  const Mlp::Vector ys = (y_train.array() - y_mean) / y_std, yvs = (y_val.array() - y_mean) / y_std;
  const torch::Tensor Y = torch::from_blob(const_cast<float*>(ys.data()), {ys.size(), 1}).clone();
  const torch::Tensor Yv = torch::from_blob(const_cast<float*>(yvs.data()), {yvs.size(), 1}).clone();

  torch::nn::Sequential net = build(static_cast<int>(x_train.rows()), o.hidden);
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(o.learning_rate));
  std::mt19937_64 rng(o.seed);
  std::vector<int64_t> order(X.size(0));
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    net->train();
    const double loss = trainEpoch(order, rng, o.batch, 1, [&](const torch::Tensor& idx) {
      adam.zero_grad();
      const torch::Tensor l = torch::mse_loss(net->forward(X.index_select(0, idx)), Y.index_select(0, idx));
      l.backward();
      adam.step();
      return l.item<double>();
    });
    if (progress) {
      torch::NoGradGuard no_grad;
      net->eval();
      const double val = Xv.size(0) ? torch::mse_loss(net->forward(Xv), Yv).item<double>() : NAN;
      progress(epoch, loss, val);
    }
  }
  if (check && check->x) {
    torch::NoGradGuard no_grad;
    net->eval();
    const torch::Tensor out = (net->forward(standard(*check->x)) * y_std + y_mean).contiguous();
    check->outputs.assign(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
  }
  return Mlp(kind, encoding, layersOf(net), mean, stdv, y_mean, y_std);
}

std::vector<float> torchOutputs(const Mlp& m, const Mlp::Matrix& x) {
  torch::NoGradGuard no_grad;
  std::vector<int> hidden;
  for (size_t i = 0; i + 1 < m.layers().size(); ++i) hidden.push_back(static_cast<int>(m.layers()[i].W.rows()));
  torch::nn::Sequential net = build(m.inputs(), hidden);
  size_t k = 0;
  for (auto& mod : net->modules(false)) {
    auto* linear = mod->as<torch::nn::Linear>();
    if (!linear) continue;
    const Mlp::Layer& l = m.layers()[k++];
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> W = l.W;
    linear->weight.copy_(torch::from_blob(const_cast<float*>(W.data()), {W.rows(), W.cols()}));
    linear->bias.copy_(torch::from_blob(const_cast<float*>(l.b.data()), {l.b.size()}));
  }
  const Mlp::Matrix standardized = ((x.colwise() - m.inputMean()).array().colwise() / m.inputStd().array()).matrix();
  const torch::Tensor out = net->forward(rows(standardized)) * m.outputStd() + m.outputMean();
  const torch::Tensor c = out.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

}  // namespace handover
