// The learned models' network (controller/learned/mlp.h): its file is checked whole, its inference is the
// network's; the reachability model scores batches like single poses; the rank metrics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "benchmarks/harness/rank_metrics.h"
#include "controller/common/input_error.h"
#include "controller/learned/learned_reachability.h"
#include "controller/learned/mlp_lanes.h"
#include "controller/learned/pose_features.h"
#include "benchmarks/harness/reachability_dataset.h"
#include "controller/common/scenes_dir.h"
#include "controller/task/ik_reachability.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/oracle/scenario_feasibility.h"

namespace handover {
namespace {

namespace fs = std::filesystem;

Mlp randomNet(const std::vector<int>& sizes, const std::string& encoding, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0, 0.2f);
  std::vector<Mlp::Layer> layers;
  for (size_t i = 1; i < sizes.size(); ++i) {
    Mlp::Layer l;
    l.W = Mlp::Matrix::NullaryExpr(sizes[i], sizes[i - 1], [&] { return n(rng); });
    l.b = Mlp::Vector::NullaryExpr(sizes[i], [&] { return n(rng); });
    layers.push_back(l);
  }
  Mlp::Vector mean = Mlp::Vector::NullaryExpr(sizes[0], [&] { return n(rng); });
  Mlp::Vector stdv = Mlp::Vector::Constant(sizes[0], 0.7f);
  return Mlp("reachability", encoding, layers, mean, stdv, 0.05f, 0.2f);
}

// The network written out by hand: standardize, ReLU layers, linear output, scale back.
float reference(const Mlp& m, const Mlp::Vector& x) {
  Mlp::Vector a = (x - m.inputMean()).cwiseQuotient(m.inputStd());
  for (size_t i = 0; i < m.layers().size(); ++i) {
    Mlp::Vector z = m.layers()[i].W * a + m.layers()[i].b;
    a = i + 1 < m.layers().size() ? Mlp::Vector(z.cwiseMax(0.0f)) : z;
  }
  return a[0] * m.outputStd() + m.outputMean();
}

class ModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    // One file per test: ctest runs the tests of this fixture in parallel.
    path_ = (fs::temp_directory_path() /
             ("handover_test_model_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".mlp"))
                .string();
    randomNet({9, 64, 64, 64, 64, 64, 1}, "rot6d").save(path_);
  }
  void TearDown() override { fs::remove(path_); }
  std::string bytes() {
    std::ifstream in(path_, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void write(const std::string& b) { std::ofstream(path_, std::ios::binary) << b; }
  void expectRefused(const std::string& says) {
    try {
      LearnedReachability::load(path_);
      ADD_FAILURE() << "loaded; expected: " << says;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  std::string path_;
};

TEST_F(ModelFile, RoundTripsAndScoresAsTheNetworkWrittenOut) {
  const Mlp saved = randomNet({9, 64, 64, 64, 64, 64, 1}, "rot6d");
  const LearnedReachability model = LearnedReachability::load(path_);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Pose> poses;
  for (int i = 0; i < 100; ++i) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(0.5 + 0.3 * u(rng), 0.4 * u(rng), 0.3 + 0.2 * u(rng));
    T.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    poses.push_back(T);
  }
  std::vector<double> batch;
  model.scoreBatch(poses, batch);
  ASSERT_EQ(batch.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    Mlp::Vector x(9);
    poseFeatures("rot6d", poses[i], x.data());
    EXPECT_NEAR(batch[i], reference(saved, x), 1e-5 * std::max(1.0, std::abs(batch[i])));
    EXPECT_NEAR(model.score(poses[i]), batch[i], 1e-5 * std::max(1.0, std::abs(batch[i]))) << "one pose as in a batch";
  }
}

TEST(MlpLanes, EqualsTheEigenForwardForAnyWidthAndBatch) {
  // Widths that are not multiples of the eight units done at once, batches that do not fill the lanes.
  for (const std::vector<int>& sizes : {std::vector<int>{9, 40, 40, 40, 40, 40, 1}, std::vector<int>{6, 13, 5, 1}}) {
    const Mlp net = randomNet(sizes, sizes[0] == 9 ? "rot6d" : "rpy", 4);
    const MlpLanes lanes(net);
    for (int n : {1, 7, 16, 17, 100}) {
      std::mt19937 rng(n);
      std::normal_distribution<float> g(0, 1);
      const Mlp::Matrix x = Mlp::Matrix::NullaryExpr(sizes[0], n, [&] { return g(rng); });
      Mlp::Vector ref;
      std::vector<Mlp::Matrix> work;
      net.forward(x, ref, work);
      std::vector<double> fast;
      lanes.forward(x, fast);
      ASSERT_EQ(static_cast<int>(fast.size()), n);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(fast[i], ref[i], 1e-5 * std::max(1.0f, std::abs(ref[i]))) << n << " " << i;
    }
  }
}

TEST_F(ModelFile, AMissingTruncatedOrMisshapenFileIsRefusedNamingIt) {
  const std::string good = bytes();
  fs::remove(path_);
  expectRefused("cannot open");
  write(good.substr(0, good.size() - 10));
  expectRefused("truncated");
  write(good + "xx");
  expectRefused("more bytes than the layers need");
  write("something else\n");
  expectRefused("not a handover-mlp model file");
  std::string s = good;
  s.replace(s.find("encoding rot6d"), 14, "encoding rpy  ");  // 6 inputs, the network has 9
  write(s);
  expectRefused("the rpy encoding has 6 inputs, the network 9");
  s = good;
  s.replace(s.find("kind reachability"), 17, "kind contact     ");
  write(s);
  expectRefused("a 'contact' model, expected 'reachability'");
  s = good;
  s.replace(s.find("layers 9 64"), 11, "layers 9 65");
  write(s);
  expectRefused("weights");
  s = good;
  const size_t w = s.find("weights\n") + 8;
  const float nan = NAN;
  s.replace(w, 4, std::string(reinterpret_cast<const char*>(&nan), 4));
  write(s);
  expectRefused("non-finite");
  write(good.substr(0, good.find("weights\n")));
  expectRefused("weights: missing");
}

TEST(RankMetrics, SpearmanAndTopOne) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {1, 4, 9, 16, 25}), 1.0, 1e-12) << "ranks, not values";
  EXPECT_NEAR(spearman({1, 1, 2, 3}, {1, 2, 3, 4}), 0.9486832980505138, 1e-12) << "ties share their mean rank";
  const TopOneAgreement t = topOneAgreement({"a", "a", "b", "b", ""}, {0.9, 0.1, 0.2, 0.8, 5}, {1.0, 0.0, 0.5, 0.45, 9});
  EXPECT_EQ(t.groups, 2);
  EXPECT_EQ(t.agreed, 1);
  EXPECT_EQ(topOneAgreement({"b", "b"}, {0.2, 0.8}, {0.5, 0.45}, 0.1).agreed, 1) << "within the tolerance";
}

}  // namespace
}  // namespace handover

namespace handover {
namespace {

// The shipped model orders the grasps the oracle offers on shipped scenarios as the IK score does.
TEST(ShippedReachability, RanksOfferedGraspsAsTheIkScoreDoes) {
  const LearnedReachability model = LearnedReachability::load(shippedReachabilityModel(scenesDir()));
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const IkReachability ik(chain, reachabilityLabelSeeds(chain, 16, 1));
  std::vector<Pose> poses;
  for (const char* s : {"location_banana_left_below", "location_cracker_box_right_side", "household_mug"})
    for (const OfferedGrasp& g : offeredGrasps(loadScenario(scenesDir() + "/scenarios/" + s + ".yaml", scenesDir()), OracleGraspConfig{}))
      poses.push_back(g.T_base_tcp);
  ASSERT_GT(poses.size(), 30u);
  std::vector<double> learned, exact(poses.size());
  model.scoreBatch(poses, learned);
  for (size_t i = 0; i < poses.size(); ++i) exact[i] = ik.score(poses[i]);
  EXPECT_GT(spearman(learned, exact), 0.85);
}

}  // namespace
}  // namespace handover

namespace handover {
namespace {

// Held-out poses have no training pose beside them: the split is by region, with a gap.
TEST(ReachabilityDataset, NoTrainingPoseWithinTheGapOfAHeldOutOneAndSeeded) {
  ReachabilityDatasetOptions o;
  o.workspace_poses = 400;
  o.ik_seeds = 3;
  const KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenesDir()));
  const std::vector<ReachabilitySample> data = makeReachabilityDataset(o, chain, {});
  int held_out = 0, train = 0;
  for (const ReachabilitySample& a : data) {
    if (a.split == DataSplit::train) {
      ++train;
      continue;
    }
    ++held_out;
    for (const ReachabilitySample& b : data)
      if (b.split == DataSplit::train) {
        ASSERT_GE((a.T_base_tcp.translation() - b.T_base_tcp.translation()).norm(), o.train_gap_m);
      }
  }
  EXPECT_GT(held_out, 20);
  EXPECT_GT(train, 150);
  EXPECT_LT(data.size(), 400u) << "training poses beside held-out ones were dropped";
  EXPECT_EQ(reachabilityCsv(makeReachabilityDataset(o, chain, {})), reachabilityCsv(data)) << "seeded";
}

}  // namespace
}  // namespace handover
