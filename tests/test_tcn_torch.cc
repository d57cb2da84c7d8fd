// The contact detector's network as trained (libtorch) against the project's inference of its export:
// equal to 1e-5 (batch normalization folded in); training is deterministic for a seed on one thread.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

#include "app/train/torch_tcn.h"

namespace handover {
namespace {

using Matrix = TemporalConvNet::Matrix;

struct Data {
  Matrix x;
  std::vector<float> y;
};

// "Contact" when the newest step's force rises well above the window's first: a stand-in for the
// simulated set, with signals of unequal scales.
Data data(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0, 1);
  Data d{Matrix(5 * 20, n), {}};
  for (int i = 0; i < n; ++i) {
    const bool contact = i % 4 == 0;
    for (int t = 0; t < 5; ++t)
      for (int c = 0; c < 20; ++c) d.x(t * 20 + c, i) = (c < 7 ? 0.1f : c < 14 ? 10.0f : 1.0f) * g(rng) + (c == 16 ? 20.0f : 0.0f);
    if (contact) d.x(4 * 20 + 16, i) += 6;
    d.y.push_back(contact ? 1.0f : 0.0f);
  }
  return d;
}

TcnTraining quick(std::uint64_t seed) {
  TcnTraining t;
  t.shape.encoder = {16, 32};
  t.shape.temporal_channels = 32;
  t.shape.head = {16};
  t.epochs = 4;
  t.batch = 64;
  t.seed = seed;
  return t;
}

TEST(TcnTorch, TheProjectsInferenceEqualsLibtorchsTo1e5) {
  torch::set_num_threads(1);
  const Data train = data(1500, 1), test = data(400, 2);
  TcnCheck check{&test.x, {}};
  const TemporalConvNet net = trainTcn(train.x, train.y, test.x, test.y, 5, 0.01, quick(1), {}, &check);
  ASSERT_EQ(net.layers().size(), 6u) << "two encoder layers, two over the history, the head's two";
  EXPECT_EQ(net.layers()[2].kernel, 3);
  TemporalConvNet::Vector ours;
  std::vector<Matrix> work;
  net.forward(test.x, ours, work);
  ASSERT_EQ(check.logits.size(), 400u);
  double worst = 0;
  int right = 0;
  for (int i = 0; i < 400; ++i) {
    worst = std::max(worst, std::abs(double(ours[i]) - check.logits[i]));
    right += (ours[i] > 0) == (test.y[i] > 0.5f);
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(right, 380) << "and it learned the rise";
}

TEST(TcnTorch, TrainingIsDeterministicForASeedOnOneThread) {
  torch::set_num_threads(1);
  const Data train = data(600, 1), val = data(100, 2);
  const TemporalConvNet a = trainTcn(train.x, train.y, val.x, val.y, 5, 0.01, quick(7));
  const TemporalConvNet b = trainTcn(train.x, train.y, val.x, val.y, 5, 0.01, quick(7));
  const TemporalConvNet c = trainTcn(train.x, train.y, val.x, val.y, 5, 0.01, quick(8));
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
