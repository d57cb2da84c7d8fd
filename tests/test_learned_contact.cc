// The learned contact detector: its network file is checked whole, its inference is the network written
// out by hand, its window samples the robot as the paper's detector; the metrics it is judged by; the
// simulated dataset is seeded and labelled by the simulator's contacts.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <unistd.h>

#include "benchmarks/harness/contact_dataset.h"
#include "benchmarks/harness/contact_evaluation.h"
#include "benchmarks/harness/contact_metrics.h"
#include "benchmarks/harness/suite.h"
#include "controller/common/input_error.h"
#include "controller/common/scenes_dir.h"
#include "controller/learned/learned_contact.h"
#include "sim/mjcf/scene_builder.h"

namespace handover {
namespace {

namespace fs = std::filesystem;
using Matrix = TemporalConvNet::Matrix;
using Vector = TemporalConvNet::Vector;

// The paper's shape, narrow: pointwise 20-16-24, temporal 3 and 3 over 5 steps, pointwise 24-8-1.
TemporalConvNet randomNet(unsigned seed = 1, int signals = kContactSignals) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0, 0.3f);
  std::vector<TemporalConvNet::Layer> layers;
  auto layer = [&](int kernel, int in, int out) {
    TemporalConvNet::Layer l;
    l.kernel = kernel;
    l.W = Matrix::NullaryExpr(out, kernel * in, [&] { return n(rng); });
    l.b = Vector::NullaryExpr(out, [&] { return n(rng); });
    layers.push_back(l);
  };
  layer(1, signals, 16);
  layer(1, 16, 24);
  layer(3, 24, 24);
  layer(3, 24, 24);
  layer(1, 24, 8);
  layer(1, 8, 1);
  const Vector mean = Vector::NullaryExpr(signals, [&] { return n(rng); });
  const Vector stdv = Vector::Constant(signals, 0.8f);
  return TemporalConvNet("contact", 5, 0.01, layers, mean, stdv);
}

// The network written out by hand, one tap and one step at a time.
float reference(const TemporalConvNet& net, const Vector& window) {
  const int c0 = net.signals();
  std::vector<Vector> steps;
  for (int t = 0; t < net.window(); ++t)
    steps.push_back((window.segment(t * c0, c0) - net.inputMean()).cwiseQuotient(net.inputStd()));
  for (size_t k = 0; k < net.layers().size(); ++k) {
    const TemporalConvNet::Layer& l = net.layers()[k];
    const int in = l.inputs();
    std::vector<Vector> next;
    for (size_t p = 0; p + l.kernel <= steps.size(); ++p) {
      Vector z = l.b;
      for (int j = 0; j < l.kernel; ++j)
        for (int o = 0; o < l.W.rows(); ++o)
          for (int c = 0; c < in; ++c) z[o] += l.W(o, j * in + c) * steps[p + j][c];
      next.push_back(k + 1 < net.layers().size() ? Vector(z.cwiseMax(0.0f)) : z);
    }
    steps = next;
  }
  EXPECT_EQ(steps.size(), 1u);
  return steps[0][0];
}

TEST(TemporalConvNet, ForwardIsTheNetworkWrittenOutForABatch) {
  const TemporalConvNet net = randomNet();
  std::mt19937 rng(2);
  std::normal_distribution<float> n(0, 1);
  const Matrix x = Matrix::NullaryExpr(5 * kContactSignals, 37, [&] { return n(rng); });
  Vector logits;
  std::vector<Matrix> work;
  net.forward(x, logits, work);
  ASSERT_EQ(logits.size(), 37);
  for (int i = 0; i < 37; ++i) EXPECT_NEAR(logits[i], reference(net, x.col(i)), 1e-5) << i;
  // One window alone gives what it gives in a batch.
  Vector one;
  net.forward(x.col(5), one, work);
  EXPECT_NEAR(one[0], logits[5], 1e-6);
}

TEST(TemporalConvNet, RefusesLayersThatDoNotEndInOneOutput) {
  TemporalConvNet::Layer a{1, Matrix::Zero(8, 20), Vector::Zero(8)}, b{3, Matrix::Zero(1, 24), Vector::Zero(1)};
  // 5 steps through one kernel of 3 leave 3 steps, not one.
  EXPECT_THROW(TemporalConvNet("contact", 5, 0.01, {a, b}, Vector::Zero(20), Vector::Ones(20)), InputError);
  TemporalConvNet::Layer c{1, Matrix::Zero(1, 9), Vector::Zero(1)};  // takes 9 channels after 8
  EXPECT_THROW(TemporalConvNet("contact", 1, 0.01, {a, c}, Vector::Zero(20), Vector::Ones(20)), InputError);
}

class ContactModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() / ("handover_test_contact_" + std::to_string(::getpid()) + ".tcn")).string();
    randomNet().save(path_);
  }
  void TearDown() override { fs::remove(path_); }
  std::string bytes() {
    std::ifstream in(path_, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void write(const std::string& b) { std::ofstream(path_, std::ios::binary | std::ios::trunc) << b; }
  void replace(const std::string& from, const std::string& to) {
    std::string b = bytes();
    const size_t at = b.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    write(b.replace(at, from.size(), to));
  }
  void expectRefused(const std::string& says) {
    try {
      LearnedContact::loadNet(path_);
      ADD_FAILURE() << "loaded; expected: " << says;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  std::string path_;
};

TEST_F(ContactModelFile, RoundTripsBitForBit) {
  const TemporalConvNet saved = randomNet(), loaded = LearnedContact::loadNet(path_);
  ASSERT_EQ(loaded.layers().size(), saved.layers().size());
  for (size_t i = 0; i < saved.layers().size(); ++i) {
    EXPECT_EQ(loaded.layers()[i].kernel, saved.layers()[i].kernel);
    EXPECT_EQ(loaded.layers()[i].W, saved.layers()[i].W);
    EXPECT_EQ(loaded.layers()[i].b, saved.layers()[i].b);
  }
  EXPECT_EQ(loaded.window(), 5);
  EXPECT_DOUBLE_EQ(loaded.period(), 0.01);
  EXPECT_EQ(loaded.inputMean(), saved.inputMean());
}

TEST_F(ContactModelFile, MissingTruncatedOrMisshapenIsAClearError) {
  const std::string whole = bytes();
  fs::remove(path_);
  expectRefused("cannot open");
  write(whole.substr(0, whole.size() - 10));
  expectRefused("truncated");
  write(whole + "xxxx");
  expectRefused("more bytes than the layers need");
  write(whole.substr(0, whole.find("weights\n")));
  expectRefused("weights: missing");
  write(whole);
  replace("layer temporal 3 24 24\nlayer temporal 3 24 24", "layer temporal 3 24 24\nlayer temporal 2 24 24");
  expectRefused("not one output");
  write(whole);
  replace("layer pointwise 16 24", "layer pointwise 17 24");
  expectRefused("layer 2: takes 17 channels");
  write(whole);
  replace("kind contact", "kind reachability");
  expectRefused("kind: a 'reachability' model, expected 'contact'");
  write(whole);
  replace("period_s 0.01", "period_s -1");
  expectRefused("period_s");
  write(whole);
  replace("handover-tcn 1", "handover-mlp 1");
  expectRefused("not a handover-tcn model file");
  // A network trained on other signals than the detector gives.
  randomNet(1, 19).save(path_);
  expectRefused("signals: 19 signals, the detector gives 20");
  // A non-finite weight.
  randomNet().save(path_);
  std::string b = bytes();
  const float inf = INFINITY;
  b.replace(b.size() - 4, 4, reinterpret_cast<const char*>(&inf), 4);
  write(b);
  expectRefused("non-finite weight");
}

TEST(ContactWindow, SamplesEveryPeriodOldestFirstAndForgetsAfterAGap) {
  ContactWindow w(5, 0.01);
  RobotState s;
  int taken = 0;
  for (int k = 0; k <= 60; ++k) {  // 1 kHz for 60 ms
    s.time = 0.001 * k;
    s.dq[0] = k;
    taken += w.add(s);
  }
  EXPECT_EQ(taken, 7);  // 0, 10, ..., 60 ms
  ASSERT_TRUE(w.full());
  std::vector<float> x(5 * kContactSignals);
  w.copyTo(x.data());
  for (int t = 0; t < 5; ++t) EXPECT_EQ(x[t * kContactSignals], 20 + 10 * t);  // 20..60 ms, oldest first
  s.time = 0.2;  // the detector was not fed for 140 ms
  EXPECT_TRUE(w.add(s));
  EXPECT_FALSE(w.full());
}

TEST(LearnedContact, FiresOnAFullWindowWhoseProbabilityReachesTheThreshold) {
  // logit = 2 (fz - 5): contact above 5 N along z, in every step (only the newest step reaches the output).
  std::vector<TemporalConvNet::Layer> layers;
  Matrix W = Matrix::Zero(1, kContactSignals);
  W(0, 16) = 2;
  layers.push_back({1, W, Vector::Constant(1, -10)});
  TemporalConvNet::Layer pick{5, Matrix::Zero(1, 5), Vector::Zero(1)};
  pick.W(0, 4) = 1;  // the newest step
  // The first layer's ReLU would clip negative logits: a bias keeps them positive, the last layer removes it.
  layers[0].b[0] = -10 + 100;
  pick.b[0] = -100;
  layers.push_back(pick);
  TemporalConvNet net("contact", 5, 0.01, layers, Vector::Zero(kContactSignals), Vector::Ones(kContactSignals));
  LearnedContact detector(net, 0.5);
  RobotState s;
  detector.reset(s);
  int first = -1;
  for (int k = 0; k < 200; ++k) {
    s.time = 0.001 * k;
    s.O_F_ext_hat_K[2] = k < 100 ? 1.0 : 8.0;
    if (detector.update(s) && first < 0) first = k;
    if (k == 95) {
      EXPECT_LT(detector.lastProbability(), 0.01);
    }
  }
  EXPECT_EQ(first, 100) << "the first sample with the force";
  EXPECT_GT(detector.lastProbability(), 0.99);
}

// logit = 2 (fz - 5) of the newest step: contact above 5 N along z (the first layer's bias keeps the
// ReLU from clipping negative logits, the last layer removes it).
TemporalConvNet wristForceNet() {
  std::vector<TemporalConvNet::Layer> layers;
  Matrix W = Matrix::Zero(1, kContactSignals);
  W(0, 16) = 2;
  layers.push_back({1, W, Vector::Constant(1, -10 + 100)});
  TemporalConvNet::Layer pick{5, Matrix::Zero(1, 5), Vector::Constant(1, -100)};
  pick.W(0, 4) = 1;
  layers.push_back(pick);
  return TemporalConvNet("contact", 5, 0.01, layers, Vector::Zero(kContactSignals), Vector::Ones(kContactSignals));
}

// The same net under a guard of 3 evaluations in a row: one evaluation every 10 ms of the 1 kHz samples.
TEST(LearnedContact, WithConsecutiveFiresOnlyAfterThatManyEvaluationsInARow) {
  const TemporalConvNet net = wristForceNet();
  EXPECT_THROW(LearnedContact(net, 0.5, 0), std::invalid_argument);
  // force(k): the wrist force at sample k; returns the first sample the detector fires at (-1: never).
  auto firstFiring = [&](int consecutive, auto force) {
    LearnedContact detector(net, 0.5, consecutive);
    RobotState s;
    detector.reset(s);
    for (int k = 0; k < 300; ++k) {
      s.time = 0.001 * k;
      s.O_F_ext_hat_K[2] = force(k);
      if (detector.update(s)) return k;
    }
    return -1;
  };
  auto step = [](int k) { return k < 100 ? 1.0 : 8.0; };
  EXPECT_EQ(firstFiring(1, step), 100);
  EXPECT_EQ(firstFiring(3, step), 120) << "the third evaluation above";
  // Above for two evaluations (100 and 110 ms), below at 120 ms, above again from 130 ms: the run restarts.
  auto broken = [](int k) { return k >= 100 && k < 120 ? 8.0 : k >= 130 ? 8.0 : 1.0; };
  EXPECT_EQ(firstFiring(3, broken), 150);
  EXPECT_EQ(firstFiring(2, broken), 110);
  // A reset between the evaluations starts the count again.
  LearnedContact detector(net, 0.5, 2);
  RobotState s;
  detector.reset(s);
  s.O_F_ext_hat_K[2] = 8.0;
  for (int k = 0; k < 100; ++k) {
    s.time = 0.001 * k;
    detector.update(s);
  }
  ASSERT_TRUE(detector.update(s));
  detector.reset(s);
  s.time = 0.1;
  EXPECT_FALSE(detector.update(s)) << "one evaluation since the reset";
  s.time = 0.11;
  EXPECT_TRUE(detector.update(s));
}

// Blanking (contact.learned_blank_s): the evaluations in the first blank_s after a reset do not count,
// so the start of the Grasp state's line, where the arm's deceleration from its approach read as contact
// (README), cannot close the gripper; later ones count as before.
TEST(LearnedContact, EvaluationsInsideTheBlankAfterAResetDoNotCount) {
  const TemporalConvNet net = wristForceNet();
  // The force is above the net's 5 N from the reset at 1.0 s on; returns the first firing time.
  auto firstFiring = [&](double blank_s, int consecutive) {
    LearnedContact detector(net, 0.5, consecutive, blank_s);
    RobotState s;
    for (int k = 0; k < 1000; ++k) {  // 1 s before the reset, fed as the window keeps its past
      s.time = 0.001 * k;
      s.O_F_ext_hat_K[2] = 8.0;
      detector.update(s);
    }
    s.time = 1.0;
    detector.reset(s);
    for (int k = 1000; k < 2000; ++k) {
      s.time = 0.001 * k;
      if (detector.update(s)) return s.time;
    }
    return -1.0;
  };
  EXPECT_NEAR(firstFiring(0, 1), 1.0, 1e-9) << "a full window at the reset";
  EXPECT_NEAR(firstFiring(0.2, 1), 1.2, 1e-9) << "the first evaluation at the blank's end";
  EXPECT_NEAR(firstFiring(0.2, 3), 1.22, 1e-9) << "then three in a row";
}

TEST(ContactMetrics, AurocCountsAndLatency) {
  EXPECT_DOUBLE_EQ(auroc({false, false, true, true}, {0.1, 0.2, 0.8, 0.9}), 1.0);
  EXPECT_DOUBLE_EQ(auroc({false, false, true, true}, {0.9, 0.8, 0.2, 0.1}), 0.0);
  EXPECT_DOUBLE_EQ(auroc({false, true}, {0.5, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(auroc({false, true, false, true}, {0.1, 0.3, 0.35, 0.8}), 0.75);
  EXPECT_TRUE(std::isnan(auroc({true, true}, {0.1, 0.2})));
  const BinaryCounts c = countAt({true, true, false, false, false, false, false, false, false, false},
                                 {0.9, 0.2, 0.7, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1}, 0.5);
  EXPECT_EQ(c.tp, 1);
  EXPECT_EQ(c.fn, 1);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.tn, 7);
  EXPECT_DOUBLE_EQ(c.accuracy(), 0.8);
  EXPECT_DOUBLE_EQ(c.allNegativeAccuracy(), 0.8) << "as good as never firing";
  EXPECT_DOUBLE_EQ(c.f1(), 0.5);
  const LatencySummary s = summarizeLatency({{0.5, 0.52}, {0.5, 0.56}, {0.5, 0.3}, {0.4, -1}, {-1, -1}, {-1, 0.2}});
  EXPECT_EQ(s.contacts, 4);
  EXPECT_EQ(s.detected, 2);
  EXPECT_EQ(s.false_alarms, 2);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.quiet, 1);
  EXPECT_NEAR(s.median_ms, 40, 1e-9);
}

// The arm and two scenarios the dataset tests draw their trials from.
struct TrialPool {
  std::string scenes = scenesDir();
  KinematicChain chain = KinematicChain::fromUrdfFile(pandaUrdfPath(scenes));
  CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(scenes), chain);
  std::vector<Scenario> scenarios{loadScenario(scenes + "/scenarios/location_cracker_box_center_side.yaml", scenes),
                                  loadScenario(scenes + "/scenarios/location_banana_center_middle.yaml", scenes)};
};

// The evaluation's firing rule is the detector's: the n-th armed window in a row at the probability, the
// count restarting below it and at each trial.
TEST(ContactEvaluation, TimesTheLearnedFiringAsTheDetectorWithConsecutive) {
  ContactDataset data;
  const std::vector<double> p = {0.9, 0.9, 0.1, 0.9, 0.9, 0.9, /* trial 1 */ 0.9, 0.9, 0.9};
  for (size_t i = 0; i < p.size(); ++i) {
    ContactSample s;
    s.trial = i < 6 ? 0 : 1;
    s.time = 0.01 * static_cast<double>(i < 6 ? i : i - 6);
    s.armed = !(s.trial == 0 && i == 0);  // trial 0's first window predates the reset
    data.samples.push_back(s);
  }
  for (int t = 0; t < 2; ++t) {
    ContactTrial trial;
    trial.trial = t;
    trial.onset = 0.02;
    data.trials.push_back(trial);
  }
  auto fired = [&](int consecutive) {
    std::istringstream csv(contactTrialsCsv(data, p, 0.5, consecutive));
    std::string line;
    std::getline(csv, line);
    std::vector<double> out;
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string field;
      for (int f = 0; f < 5; ++f) std::getline(row, field, ',');
      out.push_back(std::stod(field));
    }
    return out;
  };
  EXPECT_EQ(fired(1), (std::vector<double>{0.01, 0.0}));
  EXPECT_EQ(fired(2), (std::vector<double>{0.04, 0.01}));
  EXPECT_EQ(fired(3), (std::vector<double>{0.05, 0.02})) << "trial 1 does not continue trial 0's run";
  EXPECT_EQ(fired(4), (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(contactEvaluation(data, p, 0.5, 3)["fire_consecutive"], 3);
  // With a blank of 15 ms after the reset the windows before it do not count (against 0.01 and 0.0 above).
  std::istringstream blanked(contactTrialsCsv(data, p, 0.5, 1, 0.015));
  std::string header, row0, row1;
  std::getline(blanked, header);
  std::getline(blanked, row0);
  std::getline(blanked, row1);
  auto fifth = [](const std::string& line) {
    std::stringstream row(line);
    std::string field;
    for (int f = 0; f < 5; ++f) std::getline(row, field, ',');
    return std::stod(field);
  };
  EXPECT_DOUBLE_EQ(fifth(row0), 0.03) << "0.01 blanked, 0.02 below";
  EXPECT_DOUBLE_EQ(fifth(row1), 0.02) << "0.0 and 0.01 blanked";
  EXPECT_EQ(contactEvaluation(data, p, 0.5, 1, 0.015)["blank_s"], 0.015);
  EXPECT_THROW(contactTrialsCsv(data, p, 0.5, 0), std::invalid_argument);
}

TEST(ContactDataset, IsSeededWhateverTheJobsAndLabelledBySimulatedContact) {
  const TrialPool tp;
  const KinematicChain& chain = tp.chain;
  const std::vector<Scenario>& pool = tp.scenarios;
  ContactDatasetOptions o;
  o.samples = 900;
  o.seed = 5;
  const ContactDataset one = makeContactDataset(o, chain, tp.collision, pool);
  o.jobs = 2;
  const ContactDataset two = makeContactDataset(o, chain, tp.collision, pool);
  ASSERT_EQ(one.samples.size(), 900u);
  ASSERT_EQ(two.samples.size(), 900u);
  int positives = 0;
  double force_on = 0, force_off = 0;
  for (size_t i = 0; i < one.samples.size(); ++i) {
    const ContactSample& a = one.samples[i];
    ASSERT_EQ(a.window, two.samples[i].window) << i;
    ASSERT_EQ(a.label, two.samples[i].label) << i;
    ASSERT_EQ(a.window.size(), 5u * kContactSignals);
    positives += a.label;
    // The newest step's external force.
    const double f = Eigen::Vector3f(a.window[4 * kContactSignals + 14], a.window[4 * kContactSignals + 15], a.window[4 * kContactSignals + 16]).norm();
    (a.label ? force_on : force_off) += f;
  }
  ASSERT_GT(positives, 20);
  ASSERT_LT(positives, 880);
  EXPECT_GT(force_on / positives, 2 * force_off / (900 - positives)) << "touching shows in the wrist force";
  bool onset = false;
  for (const ContactTrial& t : one.trials) onset = onset || t.onset > 0;
  EXPECT_TRUE(onset);
  o.seed = 6;
  EXPECT_NE(makeContactDataset(o, chain, tp.collision, pool).samples[300].window, one.samples[300].window) << "another seed, other trials";
}

// With a stride, the first windows after the detector's reset (spans starting within line_start_s of it:
// the line's start, or the wait before it) are all kept.
TEST(ContactDataset, KeepsEveryWindowOfTheLinesStartWhateverTheStride) {
  const TrialPool tp;
  ContactDatasetOptions o;
  o.samples = 150;
  o.seed = 5;
  o.stride = 20;
  o.line_start_s = 0.1;
  auto startWindows = [](const ContactDataset& d) {  // per trial that ran past them
    std::map<int, int> n;
    std::map<int, bool> past;
    for (const ContactSample& s : d.samples) {
      const double span_start = s.time - 4 * 0.01;  // the window of 5 samples 10 ms apart
      if (s.armed && span_start >= -1e-9 && span_start < 0.1 - 1e-9) ++n[s.trial];
      if (span_start >= 0.1) past[s.trial] = true;
    }
    std::vector<int> counts;
    for (const auto& [trial, ran] : past) counts.push_back(n[trial]);
    return counts;
  };
  const std::vector<int> kept = startWindows(makeContactDataset(o, tp.chain, tp.collision, tp.scenarios));
  ASSERT_GE(kept.size(), 3u);
  for (int k : kept) EXPECT_EQ(k, 10);  // 0.1 s of 10 ms steps
  o.line_start_s = 0;
  const std::vector<int> strided = startWindows(makeContactDataset(o, tp.chain, tp.collision, tp.scenarios));
  ASSERT_GE(strided.size(), 3u);
  for (int k : strided) EXPECT_LE(k, 1);
}

// As the Grasp state's line after an MPC approach: it starts at the standoff tolerance with the arm moving.
TEST(ContactDataset, AMovingStartBeginsTheLineWithTheArmStillMoving) {
  const TrialPool tp;
  const KinematicChain& chain = tp.chain;
  const std::vector<Scenario>& pool = tp.scenarios;
  ContactDatasetOptions o;
  o.samples = 2400;
  o.seed = 5;
  // The joint speed of each trial's first window ending at or after the reset, the median over the trials
  // that ran and started as `moving` says (a trial from rest whose arm did not settle in 3 s starts moving
  // too; a moving-start one whose arm never came within the tolerance starts from rest).
  auto speedAtReset = [](const ContactDataset& d, bool moving) {
    std::vector<double> speeds;
    for (const ContactTrial& t : d.trials)
      for (const ContactSample& s : d.samples)
        if (s.trial == t.trial && s.time >= 0) {
          if (t.moving_start == moving) speeds.push_back(Eigen::Map<const Eigen::VectorXf>(&s.window[4 * kContactSignals], 7).norm());
          break;
        }
    std::sort(speeds.begin(), speeds.end());
    return speeds;
  };
  o.moving_start = 0;
  const std::vector<double> rest = speedAtReset(makeContactDataset(o, chain, tp.collision, pool), false);
  o.moving_start = 1;
  o.method_arrival = 0;
  const ContactDataset with = makeContactDataset(o, chain, tp.collision, pool);
  for (const ContactTrial& t : with.trials) EXPECT_EQ(t.arrival, "attractor");
  const std::vector<double> moving = speedAtReset(with, true);
  EXPECT_TRUE(speedAtReset(with, false).size() <= 1) << "nearly every trial that ran started moving";
  ASSERT_GE(rest.size(), 3u);
  ASSERT_GE(moving.size(), 3u);
  const double r = rest[rest.size() / 2], m = moving[moving.size() / 2];
  std::printf("joint speed at the reset, median: %.3f rad/s from rest, %.3f moving\n", r, m);
  EXPECT_GT(m, 3 * r);
  EXPECT_GT(m, 0.15);
}

// A method's approach from home: the MPC's and RMPflow's arrivals, each at the tolerance and moving, with
// the wrist turning faster in the line's first window than after the attractor's aligned run-up.
TEST(ContactDataset, AMethodArrivalComesFromHomeOnThatMethodsApproach) {
  const TrialPool tp;
  ContactDatasetOptions o;
  o.samples = 300;
  o.stride = 20;  // more trials for the windows
  o.seed = 5;
  o.moving_start = 1;
  // Per arrival, each moving-start trial's first window ending at or after the reset: joint speed, wrist speed.
  struct Speeds {
    std::vector<double> joints, wrist;
  };
  auto atReset = [](const ContactDataset& d) {
    std::map<std::string, Speeds> by;
    for (const ContactTrial& t : d.trials)
      for (const ContactSample& s : d.samples)
        if (s.trial == t.trial && s.time >= 0) {
          const float* dq = &s.window[4 * kContactSignals];
          if (t.moving_start) {
            by[t.arrival].joints.push_back(Eigen::Map<const Eigen::VectorXf>(dq, 7).norm());
            by[t.arrival].wrist.push_back(std::abs(dq[6]));
          }
          break;
        }
    return by;
  };
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  o.method_arrival = 0;
  const auto attractor = atReset(makeContactDataset(o, tp.chain, tp.collision, tp.scenarios));
  o.method_arrival = 1;
  const ContactDataset from_home = makeContactDataset(o, tp.chain, tp.collision, tp.scenarios);
  for (const ContactTrial& t : from_home.trials) EXPECT_TRUE(t.moving_start) << "one that never came within the tolerance is left out";
  auto methods = atReset(from_home);
  ASSERT_EQ(methods.count("attractor"), 0u);
  ASSERT_GE(methods["mpc"].joints.size(), 2u);
  ASSERT_GE(methods["rmpflow"].joints.size(), 2u);
  ASSERT_GE(attractor.at("attractor").joints.size(), 3u);
  Speeds both = methods["mpc"];
  both.joints.insert(both.joints.end(), methods["rmpflow"].joints.begin(), methods["rmpflow"].joints.end());
  both.wrist.insert(both.wrist.end(), methods["rmpflow"].wrist.begin(), methods["rmpflow"].wrist.end());
  const double a = median(attractor.at("attractor").wrist), m = median(both.wrist);
  std::printf("at the reset, median: wrist %.3f rad/s after the attractor (%zu), %.3f after a method (mpc %zu, rmpflow %zu); "
              "joints %.3f\n", a, attractor.at("attractor").wrist.size(), m, methods["mpc"].wrist.size(),
              methods["rmpflow"].wrist.size(), median(both.joints));
  EXPECT_GT(median(both.joints), 0.15) << "still moving";
  EXPECT_GT(m, 2 * a) << "the wrist still turning";
}

TEST(ShippedContactModel, LoadsWithThePapersWindow) {
  const TemporalConvNet net = LearnedContact::loadNet(shippedContactModel(scenesDir()));
  EXPECT_EQ(net.window(), 5);
  EXPECT_EQ(net.signals(), kContactSignals);
}

}  // namespace
}  // namespace handover
