// The sampling-based MPC: SIMD rollout against the double reference, kinematics against the URDF chain,
// determinism, config errors, and reaching a pose from home.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "controller/common/scenes_dir.h"
#include "controller/common/input_error.h"
#include "controller/mpc/cost_factory.h"
#include "controller/mpc/costs/self_collision_cost.h"
#include "controller/mpc/mppi.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

class MppiTest : public ::testing::Test {
 protected:
  KinematicChain chain_ = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  CollisionModel collision_ = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain_);

  Vec7 randomQ(std::mt19937& rng) const {
    Vec7 q;
    for (int j = 0; j < kDof; ++j)
      q[j] = std::uniform_real_distribution<double>(chain_.limits().q_min[j] * 0.9, chain_.limits().q_max[j] * 0.9)(rng);
    return q;
  }
  static MpcGoals everything(const Pose& tcp_goal) {
    MpcGoals g;
    g.tcp_goals = {tcp_goal, tcp_goal * Eigen::Translation3d(0.05, 0, 0), tcp_goal * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())};
    g.q_goal = pandaHome();
    g.hand = HandObstacle{tcp_goal.translation() + Eigen::Vector3d(0.1, 0.0, 0.0), 0.08};
    // Fingers toward the goal and a forearm away from it: the SIMD and the scalar path see the capsules.
    g.hand->addCapsule({g.hand->centre, g.hand->centre + Eigen::Vector3d(-0.08, 0.0, 0.05), 0.03});
    g.hand->addCapsule({g.hand->centre + Eigen::Vector3d(0.05, 0, 0), g.hand->centre + Eigen::Vector3d(0.3, 0, -0.05), 0.045});
    g.camera = Eigen::Vector3d(0.1, -1.1, 0.9);
    g.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
    return g;
  }
};

TEST_F(MppiTest, RolloutKinematicsMatchTheUrdfChain) {
  RolloutKinematics kin(chain_, collision_);
  EXPECT_TRUE(kin.unrolled());  // the Panda's structure: the unrolled path is the one checked here
  auto lanes = std::make_unique<StepKinematics<simd::vf>>();
  auto scalar = std::make_unique<StepKinematics<double>>();
  std::mt19937 rng(5);
  std::vector<Vec7> qs(simd::kLanes);
  for (int l = 0; l < simd::kLanes; ++l) {
    qs[l] = randomQ(rng);
    for (int j = 0; j < kDof; ++j) lanes->q[j][l] = static_cast<float>(qs[l][j]);
  }
  kin.compute(*lanes);
  for (size_t l = 0; l < collision_.links.size(); ++l) kin.needSpheres(*lanes, static_cast<int>(l));
  double max_err_f = 0, max_err_d = 0;
  std::vector<Pose> frames;
  for (int l = 0; l < simd::kLanes; ++l) {
    for (int j = 0; j < kDof; ++j) scalar->q[j] = qs[l][j];
    kin.compute(*scalar);
    for (size_t i = 0; i < collision_.links.size(); ++i) kin.needSpheres(*scalar, static_cast<int>(i));
    Pose T;
    Mat6x7 J;
    chain_.tipPoseJacobian(qs[l], T, J);
    chain_.forward(qs[l], frames);
    for (int r = 0; r < 3; ++r) {
      max_err_f = std::max(max_err_f, std::abs(lanes->tcp_p[r][l] - T.translation()[r]));
      max_err_d = std::max(max_err_d, std::abs(scalar->tcp_p[r] - T.translation()[r]));
      for (int c = 0; c < 3; ++c) {
        max_err_f = std::max(max_err_f, std::abs(lanes->tcp_R[r][c][l] - T.linear()(r, c)));
        max_err_d = std::max(max_err_d, std::abs(scalar->tcp_R[r][c] - T.linear()(r, c)));
      }
      for (int c = 0; c < kDof; ++c) max_err_d = std::max(max_err_d, std::abs(scalar->J[r][c] - J(r, c)) + std::abs(scalar->J[r + 3][c] - J(r + 3, c)));
    }
    for (const CollisionModel::Link& link : collision_.links)
      for (int s = link.first; s < link.first + link.count; ++s) {
        const Eigen::Vector3d c = frames[link.frame] * Eigen::Vector3d(collision_.spheres[s].head<3>());
        for (int r = 0; r < 3; ++r) {
          max_err_f = std::max(max_err_f, std::abs(lanes->sphere[s][r][l] - c[r]));
          max_err_d = std::max(max_err_d, std::abs(scalar->sphere[s][r] - c[r]));
        }
      }
  }
  EXPECT_LT(max_err_d, 1e-12);
  EXPECT_LT(max_err_f, 2e-5);  // float lanes, polynomial sin/cos
}

TEST(SimdTest, TransposeMovesLaneCOfRowRToLaneROfRowC) {
  simd::vf m[simd::kLanes];
  for (int r = 0; r < simd::kLanes; ++r)
    for (int c = 0; c < simd::kLanes; ++c) m[r][c] = static_cast<float>(100 * r + c);
  simd::transpose(m);
  for (int r = 0; r < simd::kLanes; ++r)
    for (int c = 0; c < simd::kLanes; ++c) EXPECT_EQ(m[r][c], static_cast<float>(100 * c + r)) << r << ", " << c;
}

TEST_F(MppiTest, SimdCostsMatchTheDoubleReferenceTermByTerm) {
  // Wild particles near obstacles and limits, so that every term has something to say.
  MppiConfig config;
  config.noise_std = 6.0;
  config.acceleration_scale = 1.0;
  Mppi mppi(chain_, collision_, config);
  const Vec7 q = (Vec7() << 0.3, 0.2, -0.2, -2.6, 0.1, 2.9, 0.5).finished();
  const Vec7 dq = (Vec7() << 0.8, -0.6, 0.5, 0.9, -1.0, 0.7, 1.2).finished();
  Pose goal = chain_.tipPose(q);
  goal.translation() += Eigen::Vector3d(0.03, 0.02, -0.02);
  MpcGoals goals = everything(goal);
  goals.hand->centre = goal.translation() + Eigen::Vector3d(0.0, 0.12, 0.0);
  mppi.iterate(q, dq, goals);  // fills the particles' actions
  ASSERT_EQ(mppi.terms().size(), costTermNames().size());
  std::vector<double> nonzero(mppi.terms().size(), 0);
  for (int b = 0; b < mppi.numBlocks(); ++b) {
    std::vector<simd::vf> per_term(mppi.terms().size(), simd::vf{});
    mppi.rolloutBlock(b, q, dq, &per_term);
    for (int l = 0; l < simd::kLanes; ++l) {
      const int p = b * simd::kLanes + l;
      if (p >= config.particles) break;
      std::vector<double> ref;
      mppi.referenceCost(p, q, dq, goals, &ref);
      for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_NEAR(per_term[i][l], ref[i], 1e-3 * std::abs(ref[i]) + 0.05) << mppi.terms()[i]->name() << " particle " << p;
        nonzero[i] += ref[i] > 0;
      }
    }
  }
  // Every term was exercised by some particle (joint_goal and pose_goal always are).
  for (size_t i = 0; i < nonzero.size(); ++i) EXPECT_GT(nonzero[i], 0) << mppi.terms()[i]->name();
}

// The settling hinge is about the goal's pose: at the goal's position with the wrist still turned by the
// hinge's angle it is off, so the arm may turn; aligned it costs the joint speed in full.
TEST(GoalVelocityCostTest, HingesOnTheGoalsOrientationAsWellAsItsPosition) {
  MpcGoals goals;
  goals.tcp_goals = {Pose::Identity()};
  PreparedGoals<double> g;
  g.prepare(goals);
  auto k = std::make_unique<StepKinematics<double>>();
  for (int j = 0; j < kDof; ++j) k->dq[j] = 0.5;
  auto costAt = [&](double angle_deg, double angle_radius_deg) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int r = 0; r < 3; ++r) {
      k->tcp_p[r] = r == 0 ? 0.03 : 0.0;  // 3 cm from the goal: the position hinge at 0.8
      for (int c = 0; c < 3; ++c) k->tcp_R[r][c] = R(r, c);
    }
    GoalVelocityCostConfig config;
    config.angle_radius_deg = angle_radius_deg;
    double cost = 0;
    GoalVelocityCost(config).add(*k, g, cost);
    return cost;
  };
  const double full = 50 * 7 * 0.25 * 0.8;
  EXPECT_NEAR(costAt(0, 60), full, 1e-9);
  EXPECT_NEAR(costAt(70, 180), full, 1e-9) << "180: position alone, as STORM's";
  EXPECT_EQ(costAt(60, 60), 0.0);
  EXPECT_EQ(costAt(75, 60), 0.0);
  const double half = costAt(30, 60);  // ||I - R||_F grows nearly linearly: about half the hinge at half the angle
  EXPECT_GT(half, 0.45 * full);
  EXPECT_LT(half, 0.55 * full);
}

TEST_F(MppiTest, CollisionTermsAreZeroAtHomeAndPositiveInContact) {
  Mppi mppi(chain_, collision_, MppiConfig{});
  MpcGoals goals;
  goals.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  const Pose tcp = chain_.tipPose(pandaHome());
  std::vector<double> per;
  mppi.iterate(pandaHome(), Vec7::Zero(), goals);
  auto costOf = [&](const std::string& name) {
    mppi.referenceCost(2, pandaHome(), Vec7::Zero(), goals, &per);  // a zero-acceleration particle
    for (size_t i = 0; i < per.size(); ++i)
      if (mppi.terms()[i]->name() == name) return per[i];
    return -1.0;
  };
  EXPECT_EQ(costOf("table_collision"), 0.0);
  EXPECT_EQ(costOf("self_collision"), 0.0);
  EXPECT_EQ(costOf("joint_limits"), 0.0);
  goals.hand = HandObstacle{tcp.translation(), 0.05};
  EXPECT_GT(costOf("hand_collision"), 1000.0);
  goals.camera = tcp.translation() + Eigen::Vector3d(0, -1, 0);
  goals.hand = HandObstacle{tcp.translation() + Eigen::Vector3d(0, 0.6, 0), 0.05};  // the TCP is between them
  EXPECT_GT(costOf("occlusion"), 100.0);
  // The palm sphere far away, a finger capsule through the gripper: the capsule alone makes the cost.
  goals.camera.reset();
  goals.hand = HandObstacle{tcp.translation() + Eigen::Vector3d(0, 0.6, 0), 0.05};
  EXPECT_EQ(costOf("hand_collision"), 0.0);
  goals.hand->addCapsule({tcp.translation() + Eigen::Vector3d(0, 0.6, 0), tcp.translation() + Eigen::Vector3d(0, -0.05, 0), 0.02});
  EXPECT_GT(costOf("hand_collision"), 1000.0);
}

// The self-collision term tests a link pair's spheres only where the pair's bounding spheres meet: on
// random configurations, folded ones among them, its cost is the sum over every sphere pair of every
// configured link pair.
TEST_F(MppiTest, SelfCollisionBoundCullsChangeNoCost) {
  RolloutKinematics kin(chain_, collision_);
  const SelfCollisionCostConfig config;
  SelfCollisionCost term(kin, config);
  PreparedGoals<double> g;
  g.prepare(MpcGoals{});
  auto k = std::make_unique<StepKinematics<double>>();
  std::mt19937 rng(7);
  int in_contact = 0;
  for (int n = 0; n < 30000; ++n) {
    const Vec7 q = randomQ(rng);
    for (int j = 0; j < kDof; ++j) k->q[j] = q[j];
    kin.compute(*k);  // no sphere centres yet: the term asks for the ones it tests
    double cost = 0;
    term.add(*k, g, cost);
    for (int l = 0; l < static_cast<int>(collision_.links.size()); ++l) kin.needSpheres(*k, l);
    double all_pairs = 0;
    for (const auto& [a, b] : collision_.self_pairs)
      for (int i = collision_.links[a].first; i < collision_.links[a].first + collision_.links[a].count; ++i)
        for (int j = collision_.links[b].first; j < collision_.links[b].first + collision_.links[b].count; ++j) {
          const double d = std::sqrt(std::pow(k->sphere[i][0] - k->sphere[j][0], 2) + std::pow(k->sphere[i][1] - k->sphere[j][1], 2) +
                                     std::pow(k->sphere[i][2] - k->sphere[j][2], 2));
          all_pairs += std::max(collision_.spheres[i][3] + collision_.spheres[j][3] - d, 0.0);
        }
    ASSERT_NEAR(cost, config.weight * all_pairs, 1e-9 * (1 + cost)) << "configuration " << n;
    in_contact += all_pairs > 0;
  }
  EXPECT_GT(in_contact, 40) << "too few folded configurations to test the cull";
}

TEST_F(MppiTest, SameSeedSamePlanOtherSeedOtherPlan) {
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() += Eigen::Vector3d(0.1, 0.2, 0.0);
  MpcGoals goals;
  goals.tcp_goals = {goal};
  auto run = [&](std::uint64_t seed) {
    MppiConfig c;
    c.seed = seed;
    Mppi m(chain_, collision_, c);
    for (int i = 0; i < 5; ++i) {
      m.iterate(pandaHome(), Vec7::Zero(), goals);
      m.shift();
    }
    return m.mean();
  };
  const auto a = run(3), b = run(3), c = run(4);
  for (size_t t = 0; t < a.size(); ++t) EXPECT_EQ(a[t], b[t]);
  EXPECT_NE(a[0], c[0]);
}

TEST_F(MppiTest, TwoThreadsGiveTheSameIterationsAsOne) {
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() += Eigen::Vector3d(0.1, 0.2, -0.1);
  const MpcGoals goals = everything(goal);
  auto run = [&](int threads, std::vector<double>* costs) {
    MppiConfig c;
    c.threads = threads;
    c.particles = 203;  // blocks do not split evenly, the last one is partly padding
    Mppi m(chain_, collision_, c);
    for (int i = 0; i < 4; ++i) {
      m.iterate(pandaHome(), Vec7::Constant(0.1), goals);
      m.shift();
    }
    *costs = m.particleCosts();
    return m.mean();
  };
  std::vector<double> c1, c2, c3;
  const auto a = run(1, &c1), b = run(2, &c2), c = run(3, &c3);
  for (size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t], b[t]);  // bit for bit
    EXPECT_EQ(a[t], c[t]);
  }
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(c1, c3);
}

// The update against the rule computed here in double from the particles' costs and actions: the mean
// moves by step_size toward the softmax(-cost / beta)-weighted mean (the groups' partial sums are exact).
TEST_F(MppiTest, TheUpdateIsTheSoftmaxWeightedMeanOfTheParticles) {
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() += Eigen::Vector3d(0.1, 0.2, -0.1);
  const MpcGoals goals = everything(goal);
  MppiConfig c;
  c.particles = 203;  // 13 blocks over 8 groups, the last block partly padding
  c.beta = 200;       // many particles share the weight
  c.step_size = 0.7;
  Mppi m(chain_, collision_, c);
  m.iterate(pandaHome(), Vec7::Constant(0.1), goals);  // a mean that is not zero
  const std::vector<Vec7> before = m.mean();
  m.iterate(pandaHome(), Vec7::Constant(0.1), goals);
  const std::vector<double>& cost = m.particleCosts();
  const double least = *std::min_element(cost.begin(), cost.begin() + c.particles);
  double z = 0, largest_share = 0;
  for (int p = 0; p < c.particles; ++p) z += std::exp(-(cost[p] - least) / c.beta);
  std::vector<Vec7> expected(m.horizon(), Vec7::Zero());
  for (int p = 0; p < c.particles; ++p) {
    const double w = std::exp(-(cost[p] - least) / c.beta) / z;
    largest_share = std::max(largest_share, w);
    for (int t = 0; t < m.horizon(); ++t)
      for (int j = 0; j < kDof; ++j) expected[t][j] += w * m.action(p, t, j);
  }
  EXPECT_LT(largest_share, 0.5);  // the test weighs many particles, not one
  double worst = 0, moved = 0;
  for (int t = 0; t < m.horizon(); ++t) {
    const Vec7 want = (1 - c.step_size) * before[t] + c.step_size * expected[t];
    worst = std::max(worst, (want - m.mean()[t]).cwiseAbs().maxCoeff());
    moved = std::max(moved, (m.mean()[t] - before[t]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);  // float sums of accelerations of a few rad/s^2
  EXPECT_GT(moved, 1e-3);
}

TEST(SimdTest, SumLanesAddsEachElementsLanes) {
  for (int n : {5, 16, 37}) {
    std::vector<simd::vf> in(n);
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < simd::kLanes; ++l) in[i][l] = static_cast<float>(i + 0.25 * l);
    std::vector<float> out(n, -1.0f);
    simd::sumLanes(in.data(), n, out.data());
    for (int i = 0; i < n; ++i)
      EXPECT_FLOAT_EQ(out[i], simd::kLanes * i + 0.25f * simd::kLanes * (simd::kLanes - 1) / 2) << n << ": " << i;
  }
}

TEST_F(MppiTest, ReachesAStaticPoseFromHomeWithinOneCentimetreAndFiveDegrees) {
  Mppi mppi(chain_, collision_, MppiConfig{});
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() += Eigen::Vector3d(0.25, 0.2, -0.15);
  goal.linear() = goal.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MpcGoals goals;
  goals.tcp_goals = {goal};
  goals.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  Vec7 q = pandaHome(), dq = Vec7::Zero();
  const double dt = mppi.config().dt[0];
  double reached_at = -1;
  const JointLimits& L = chain_.limits();
  for (double t = 0; t < 5.0; t += dt) {
    mppi.iterate(q, dq, goals);
    dq += mppi.firstAction() * dt;
    q += dq * dt;
    mppi.shift();
    ASSERT_TRUE((q.array() >= L.q_min.array()).all() && (q.array() <= L.q_max.array()).all()) << q.transpose();
    ASSERT_TRUE((dq.cwiseAbs().array() <= L.dq_max.array()).all());
    const Pose T = chain_.tipPose(q);
    const double pos = (T.translation() - goal.translation()).norm();
    const double rot = Eigen::AngleAxisd(T.linear().transpose() * goal.linear()).angle();
    if (pos < 0.01 && rot < 5 * M_PI / 180) {
      reached_at = t;
      break;
    }
  }
  std::printf("reached the pose after %.2f s\n", reached_at);
  EXPECT_GT(reached_at, 0.0);
}

TEST_F(MppiTest, ConfigErrorsNameTheKey) {
  auto expectError = [&](const std::string& yaml, const std::string& key) {
    try {
      CostsConfig costs;
      loadConfig(YamlReader::fromString(yaml, "mpc.yaml"), costs);
      FAIL() << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mpc.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expectError("{no_such_cost: {weight: 1}}", "no_such_cost: unknown key");
  expectError("{pose_goal: {wieght: 1}}", "pose_goal.wieght: unknown key");
  expectError("{stop: {weight: -3}}", "stop.weight");
  expectError("{occlusion: {radius: abc}}", "occlusion.radius: expected a finite number");
  MppiConfig c;
  EXPECT_THROW(loadConfig(YamlReader::fromString("{particles: 0}", "mpc.yaml"), c), InputError);
  EXPECT_THROW(loadConfig(YamlReader::fromString("{horizon: 3}", "mpc.yaml"), c), InputError);
  EXPECT_THROW(loadConfig(YamlReader::fromString("{threads: 0}", "mpc.yaml"), c), InputError);
  EXPECT_THROW(CollisionModel::fromYamlFile(kScenes + "/panda/panda.urdf", chain_), InputError);
}

// setTermEnabled switches exactly the named term; an unknown name is refused.
TEST_F(MppiTest, ATermSwitchedOffByNameIsNotBuilt) {
  CostsConfig costs;
  setTermEnabled(costs, "occlusion", false);
  RolloutKinematics kin(chain_, collision_);
  const auto terms = makeCostTerms(costs, kin, chain_.limits());
  EXPECT_EQ(terms.size(), costTermNames().size() - 1);
  for (const auto& t : terms) EXPECT_NE(t->name(), "occlusion");
  EXPECT_THROW(setTermEnabled(costs, "no_such_term", false), std::invalid_argument);
}

// A term adding one per step, on both paths.
class OnePerStep final : public CostTermT<OnePerStep> {
 public:
  OnePerStep() : CostTermT("one_per_step") {}
  template <typename V, typename S>
  void eval(const StepKinematics<V>&, const PreparedGoals<S>&, V& cost) const { cost = cost + S(1); }
};

TEST_F(MppiTest, AnAddedTermCountsInEveryParticlesCost) {
  MppiConfig config;
  config.particles = 64;
  Mppi plain(chain_, collision_, config), more(chain_, collision_, config);
  more.addTerm(std::make_unique<OnePerStep>());
  ASSERT_EQ(more.terms().size(), plain.terms().size() + 1);
  EXPECT_EQ(more.terms().back()->name(), "one_per_step");
  const MpcGoals goals = everything(chain_.tipPose(pandaHome()) * Eigen::Translation3d(0.1, 0.1, 0.1));
  plain.iterate(pandaHome(), Vec7::Zero(), goals);
  more.iterate(pandaHome(), Vec7::Zero(), goals);
  // The same constant on every particle leaves the weights, so the sampled actions agree; each cost is up
  // by one per horizon step.
  for (int p : {0, 5, 63}) {
    EXPECT_NEAR(more.referenceCost(p, pandaHome(), Vec7::Zero(), goals, nullptr) -
                    plain.referenceCost(p, pandaHome(), Vec7::Zero(), goals, nullptr),
                plain.horizon(), 1e-6) << p;
    EXPECT_NEAR(more.particleCosts()[p] - plain.particleCosts()[p], plain.horizon(), 1e-2 + 1e-6 * plain.particleCosts()[p]) << p;  // float lanes
  }
  EXPECT_THROW(more.addTerm(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace handover
