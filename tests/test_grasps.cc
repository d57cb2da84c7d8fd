// Grasps: antipodal sampling on the true geometry, the oracle source's hand and table rejection, the
// baseline's selection cost and the IK reachability.
#include <gtest/gtest.h>

#include <set>

#include "controller/robot/panda_constants.h"
#include "controller/task/grasp_selector.h"
#include "controller/task/ik_reachability.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/scenario/shape_distance.h"
#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::kScenes;

TEST(AntipodalGrasps, EveryObjectHasGraspsThatCloseOnItWithTheGripperClear) {
  const GripperGeometry gripper;
  const auto open = gripper.surfacePoints(gripper.max_width);
  for (const std::string& name : objectNames(kScenes)) {
    const ObjectSpec object = loadObjectSpec(kScenes, name);
    const std::vector<ObjectGrasp> grasps = sampleAntipodalGrasps(object);
    EXPECT_GE(grasps.size(), 12u) << name;
    for (const ObjectGrasp& g : grasps) {
      EXPECT_LE(g.width, gripper.max_width - 0.01) << name;
      EXPECT_GE(g.score, 0.0);
      EXPECT_LE(g.score, 1.0);
      double nearest = 1;
      for (const Eigen::Vector3d& p : open) nearest = std::min(nearest, objectDistance(object, Pose::Identity(), g.T_object_tcp * p));
      EXPECT_GE(nearest, 0.003) << name;
      EXPECT_TRUE(g.T_object_tcp.linear().isUnitary(1e-9));
      EXPECT_NEAR(g.T_object_tcp.linear().determinant(), 1, 1e-9);
    }
    std::printf("%-14s %3zu grasps\n", name.c_str(), grasps.size());
  }
}

TEST(AntipodalGrasps, CrackerBoxIsGraspedAcrossIts60mmFromAbove) {
  const ObjectSpec box = loadObjectSpec(kScenes, "cracker_box");
  int top_down = 0;
  for (const ObjectGrasp& g : sampleAntipodalGrasps(box)) {
    const Eigen::Matrix3d& R = g.T_object_tcp.linear();
    if (R.col(2).dot(-Eigen::Vector3d::UnitZ()) > 0.999 && std::abs(R.col(1).x()) > 0.999) {
      ++top_down;
      EXPECT_NEAR(g.width, 0.06, 1e-12);
    }
  }
  EXPECT_GE(top_down, 3);
}

// The least distance from the hand to the fingers of any of `grasps` closed on its object (to its width).
double closedFingersToHand(const std::vector<GraspCandidate>& grasps, const std::vector<HandPrimitive>& hand, const Pose& T_palm) {
  const GripperGeometry gripper;
  double closest = 1;
  for (const GraspCandidate& g : grasps)
    for (double side : {1.0, -1.0})
      for (const Eigen::Vector3d& p : gripper.fingerSurfacePoints(side, g.width, 0.015))
        closest = std::min(closest, handDistance(hand, T_palm, g.T_base_grasp * p));
  return closest;
}

TEST(OracleGraspSource, DropsGraspsThatWouldTouchTheHand) {
  testing_support::HandoverRig rig(testing_support::scenario("object: pepper_bottle\nholding: base\nlocation: center\napproach: {duration_s: 0}\n"));
  OracleGraspConfig config;
  OracleGraspSource source(*rig.handover, config, 1);
  const std::vector<GraspCandidate> grasps = source.generate(0);
  EXPECT_GT(grasps.size(), 5u);
  EXPECT_LT(static_cast<int>(grasps.size()), source.graspsOnObject()) << "some grasps go through the hand";
  const GripperGeometry gripper;
  const auto hand = rig.handover->scenario().hand.posed("wrap_large");
  const Pose T_palm = rig.handover->human().palmPose();
  for (const GraspCandidate& g : grasps)
    for (const Eigen::Vector3d& p : gripper.surfacePoints(gripper.max_width, 0.015))
      ASSERT_GE(handDistance(hand, T_palm, g.T_base_grasp * p), config.hand_clearance - 1e-9);
  EXPECT_GE(closedFingersToHand(grasps, hand, T_palm), config.hand_clearance - 1e-9);  // closed on the object, too
  // Same seed, same grasps; the noise moves them by millimetres.
  OracleGraspSource again(*rig.handover, config, 1);
  const auto repeat = again.generate(0);
  ASSERT_EQ(repeat.size(), grasps.size());
  for (size_t i = 0; i < grasps.size(); ++i) EXPECT_TRUE(repeat[i].T_base_grasp.isApprox(grasps[i].T_base_grasp));
  std::printf("%zu of %d grasps clear of the hand\n", grasps.size(), source.graspsOnObject());
}

// The towel, held its first way: the open gripper clear of the hand by 1.5 cm, the lower finger closed
// up onto the towel beside the little finger and touched it (mpc-goalset, seed 1, at 1dcc66e). Offered
// grasps keep their clearance with the fingers closed on the object.
TEST(OracleGraspSource, KeepsTheClosedFingersClearOfTheHand) {
  testing_support::HandoverRig rig(testing_support::scenario("object: towel\nlocation: center\nseed: 38\napproach: {duration_s: 0}\n"));
  OracleGraspConfig config;
  config.position_noise = config.rotation_noise = 0;
  OracleGraspSource source(*rig.handover, config, 1);
  const std::vector<GraspCandidate> grasps = source.generate(0);
  ASSERT_GE(grasps.size(), 1u);  // 2 of the towel's 40 (4 when the open gripper alone was checked)
  const Scenario& s = rig.handover->scenario();
  const double closest = closedFingersToHand(grasps, s.hand.posed(s.holdingWay().grip), rig.handover->human().palmPose());
  EXPECT_GE(closest, config.hand_clearance - 1e-9);
  std::printf("%zu of %d grasps; closed fingers at least %.1f mm from the hand\n", grasps.size(), source.graspsOnObject(), closest * 1000);
}

// A grasp near the hand passes the clearance check on some noise draws and not on others; once offered,
// it stays until it has failed forget_after updates in a row (the camera's tracker keeps its grasps so).
TEST(OracleGraspSource, KeepsAnOfferedGraspUntilItFailedForgetAfterUpdatesInARow) {
  testing_support::HandoverRig rig(testing_support::scenario("object: pepper_bottle\nholding: base\nlocation: center\napproach: {duration_s: 0}\n"));
  OracleGraspConfig config;
  config.position_noise = 0.01;  // more flicker to test on
  config.forget_after = 1;
  OracleGraspSource each(*rig.handover, config, 5);
  config.forget_after = 3;
  OracleGraspSource kept(*rig.handover, config, 5);  // the same seed: the same draws
  auto ids = [](const std::vector<GraspCandidate>& grasps) {
    std::set<int> out;
    for (const GraspCandidate& g : grasps) out.insert(g.id);
    return out;
  };
  std::vector<std::set<int>> passed;
  int flickers = 0;
  for (int k = 0; k < 30; ++k) {
    passed.push_back(ids(each.generate(0)));
    const std::set<int> offered = ids(kept.generate(0));
    std::set<int> expected;
    for (int j = std::max(0, k - 2); j <= k; ++j) expected.insert(passed[j].begin(), passed[j].end());
    EXPECT_EQ(offered, expected) << "update " << k;
    flickers += static_cast<int>(offered.size() - passed.back().size());
  }
  EXPECT_GT(flickers, 10) << "the noise should make some grasps flicker";
}

TEST(Reachability, JointLimitWeightsAreOneMidRangeAndVanishAtTheLimits) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const JointLimits& L = chain.limits();
  const Vec7 mid = (L.q_min + L.q_max) / 2;
  EXPECT_TRUE(jointLimitWeights(L, mid).isApprox(Vec7::Ones()));
  Vec7 near = mid;
  near[3] = L.q_max[3] - 1e-3;
  EXPECT_LT(jointLimitWeights(L, near)[3], 0.01);
  EXPECT_GT(weightedManipulability(chain, pandaHome()), 0.0);
}

TEST(Reachability, ReachablePosesScorePositiveAndFarOnesNegative) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const IkReachability reach(chain, defaultIkSeeds());
  const Pose home = chain.tipPose(pandaHome());
  const double at_home = reach.score(home);
  EXPECT_NEAR(at_home, weightedManipulability(chain, pandaHome()), 0.03);  // IK may find a better redundant solution
  Pose far = home;
  far.translation() = Eigen::Vector3d(1.5, 0, 0.3);
  const double beyond = reach.score(far);
  EXPECT_LT(beyond, -0.3) << "about the distance it falls short";
  // Toward the edge of the workspace the arm stretches out toward its singularity: reachable, but less
  // and less manipulable.
  Pose mid = home, edge = home;
  mid.translation() = Eigen::Vector3d(0.60, 0, 0.25);
  edge.translation() = Eigen::Vector3d(0.76, 0, 0.25);
  const double at_mid = reach.score(mid), at_edge = reach.score(edge);
  EXPECT_GT(at_edge, 0);
  EXPECT_LT(at_edge, 0.9 * at_mid);
  std::printf("R(home) %.4f, R(0.60 m) %.4f, R(0.76 m) %.4f, R(1.5 m) %.3f\n", at_home, at_mid, at_edge, beyond);
}

GraspCandidate grasp(double x, double score, int id) {
  GraspCandidate g;
  g.T_base_grasp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // pointing down
  g.T_base_grasp.translation() = Eigen::Vector3d(x, 0, 0.3);
  g.score = score;
  g.id = id;
  return g;
}

TEST(GraspSelector, PrefersScoreAboveTheMinimumThenNearHomeThenThePreviousGrasp) {
  Pose home = Pose::Identity();
  home.linear() = grasp(0, 1, 0).T_base_grasp.linear();
  home.translation() = Eigen::Vector3d(0.3, 0, 0.5);
  GraspSelectionConfig config;
  GraspSelector selector(config, nullptr, home);
  // A poor grasp near home loses to a good one farther away.
  auto picked = selector.select({grasp(0.35, 0.1, 1), grasp(0.6, 0.9, 2)});
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->id, 2);
  // Among good grasps, near home wins...
  selector.reset();
  EXPECT_EQ(selector.select({grasp(0.7, 0.9, 3), grasp(0.5, 0.9, 4)})->id, 4);
  // ...and once chosen, a grasp stays chosen against a slightly better-placed newcomer (w_prev).
  EXPECT_EQ(selector.select({grasp(0.5, 0.9, 4), grasp(0.45, 0.9, 5)})->id, 4);
  EXPECT_FALSE(selector.select({}).has_value());
}

TEST(GraspSelector, ReachabilityDropsUnreachableGraspsAndPicksTheBetterFlip) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const IkReachability reach(chain, defaultIkSeeds());
  GraspSelector selector({}, &reach, chain.tipPose(pandaHome()));
  // 1.4 m out is beyond the arm; it must not be picked even though it scores best.
  auto picked = selector.select({grasp(1.4, 1.0, 1), grasp(0.55, 0.7, 2)});
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->id, 2);
  EXPECT_TRUE(selector.ranked({grasp(1.4, 1.0, 1)}).empty());
  // The pick is one of the two flips of grasp 2.
  const Pose& T = picked->T_base_grasp;
  const Pose original = grasp(0.55, 0.7, 2).T_base_grasp;
  EXPECT_TRUE(T.translation().isApprox(original.translation()));
  EXPECT_TRUE(T.linear().isApprox(original.linear()) || T.linear().isApprox(flippedGrasp(original).linear()));
}

}  // namespace
}  // namespace handover
