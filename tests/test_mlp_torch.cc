// The trainer's networks against the project's inference: equal to libtorch's to 1e-5; training is
// deterministic for a seed on one thread.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

#include "app/train/torch_mlp.h"

namespace handover {
namespace {

struct Data {
  Mlp::Matrix x;
  Mlp::Vector y;
};

// y = a smooth function of 6 inputs, as a stand-in for the IK score.
Data data(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  Data d{Mlp::Matrix(6, n), Mlp::Vector(n)};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 6; ++k) d.x(k, i) = u(rng);
    d.y[i] = std::sin(2 * d.x(0, i)) + d.x(1, i) * d.x(2, i) - 0.5f * d.x(5, i);
  }
  return d;
}

MlpTraining quick(std::uint64_t seed) {
  MlpTraining t;
  t.epochs = 5;
  t.seed = seed;
  return t;
}

TEST(MlpTorch, TheProjectsInferenceEqualsLibtorchsTo1e5) {
  torch::set_num_threads(1);
  const Data train = data(2000, 1), test = data(500, 2);
  TorchCheck check{&test.x, {}};
  const Mlp net = trainMlp("reachability", "rpy", train.x, train.y, test.x, test.y, quick(1), {}, &check);
  Mlp::Vector ours;
  std::vector<Mlp::Matrix> work;
  net.forward(test.x, ours, work);
  const std::vector<float>& theirs = check.outputs;  // the trained module itself, not a copy of the export
  const std::vector<float> rebuilt = torchOutputs(net, test.x);  // the export run by libtorch: the arithmetic
  ASSERT_EQ(rebuilt.size(), 500u);
  ASSERT_EQ(theirs.size(), 500u);
  double worst = 0;
  for (int i = 0; i < 500; ++i)
    worst = std::max({worst, std::abs(double(ours[i]) - theirs[i]), std::abs(double(ours[i]) - rebuilt[i])});
  EXPECT_LT(worst, 1e-5);
  // And it learned something: better than predicting the mean.
  double err = 0, var = 0;
  for (int i = 0; i < 500; ++i) {
    err += (ours[i] - test.y[i]) * (ours[i] - test.y[i]);
    var += (test.y[i] - test.y.mean()) * (test.y[i] - test.y.mean());
  }
  EXPECT_LT(err, 0.5 * var);
}

TEST(MlpTorch, TrainingIsDeterministicForASeedOnOneThread) {
  torch::set_num_threads(1);
  const Data train = data(1000, 1), val = data(200, 2);
  const Mlp a = trainMlp("reachability", "rpy", train.x, train.y, val.x, val.y, quick(7));
  const Mlp b = trainMlp("reachability", "rpy", train.x, train.y, val.x, val.y, quick(7));
  const Mlp c = trainMlp("reachability", "rpy", train.x, train.y, val.x, val.y, quick(8));
  ASSERT_EQ(a.layers().size(), 6u) << "the paper's 5 hidden layers and the output";
  bool all_equal = true, any_differs = false;
  for (size_t i = 0; i < a.layers().size(); ++i) {
    all_equal = all_equal && a.layers()[i].W == b.layers()[i].W && a.layers()[i].b == b.layers()[i].b;
    any_differs = any_differs || a.layers()[i].W != c.layers()[i].W;
  }
  EXPECT_TRUE(all_equal) << "the same seed gives the same weights, bit for bit";
  EXPECT_TRUE(any_differs) << "another seed gives other weights";
}

}  // namespace
}  // namespace handover
