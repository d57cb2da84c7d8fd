// The MPC's branch guide: goals IK reaches from the arm's configuration are left to the MPC; from the
// configuration location_pepper_bottle_center_cap's MPC stalled in (joints 4 and 6 at their limits, 57
// degrees off), it heads for a clear configuration at a goal and hands back on arrival; a goal out of
// reach is reported once per check; pose goals the arm stops getting closer to, though IK reaches them,
// send it to a clear configuration at a goal.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "controller/motion/branch_guide.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

Pose pose(const std::vector<double>& rows) {  // 3 x 4, row major
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = rows[4 * r + c];
  return T;
}

class Guide : public ::testing::Test {
 protected:
  Guide()
      : chain_(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")),
        collision_(CollisionModel::fromYamlFile(kScenes + "/panda/collision_spheres.yaml", chain_)) {
    obstacles_.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
    obstacles_.hand = HandObstacle{Eigen::Vector3d(0.600, 0.002, 0.299), 0.07};
  }
  KinematicChain chain_;
  CollisionModel collision_;
  MotionObstacles obstacles_;
};

TEST_F(Guide, GoalsReachableFromHereAreLeftToTheMpc) {
  BranchGuide guide(chain_, collision_, {}, 0.15, 0.05);
  Vec7 q = pandaHome();
  q[0] += 0.4;
  q[3] += 0.3;
  const std::vector<Pose> goals{chain_.tipPose(q)};
  EXPECT_FALSE(guide.update(0.0, pandaHome(), goals, obstacles_));
  EXPECT_FALSE(guide.unreachable());
  EXPECT_EQ(guide.detours(), 0);
}

TEST_F(Guide, FromTheStallItHeadsForAClearConfigurationAtAGoalAndHandsBackOnArrival) {
  BranchGuideConfig config;
  BranchGuide guide(chain_, collision_, config, 0.15, 0.05);
  // Recorded at 9 s of location_pepper_bottle_center_cap, mpc, seed 1, oracle (before the guide).
  Vec7 stall;
  stall << 0.197071446, 0.0924254866, -0.198693817, -2.89178089, -0.0390785047, 3.56188132, 0.701615615;
  const std::vector<Pose> goals{
      pose({0.00740611858, 0.0170794958, 0.999826705, 0.448827619, -0.0116570224, -0.999784713, 0.0171651267,
            -0.00112034885, 0.999904627, -0.0117821293, -0.00720542807, 0.165848421}),
      pose({-0.00740611858, -0.0170794958, 0.999826705, 0.448827619, 0.0116570224, 0.999784713, 0.0171651267,
            -0.00112034885, -0.999904627, 0.0117821293, -0.00720542807, 0.165848421})};
  const std::optional<Vec7> detour = guide.update(9.0, stall, goals, obstacles_);
  ASSERT_TRUE(detour);
  EXPECT_EQ(guide.detours(), 1);
  EXPECT_FALSE(guide.unreachable());
  // At a goal, within the tolerance the task's standoff check leaves (3 cm, 20 degrees).
  const Pose T = chain_.tipPose(*detour);
  bool at_goal = false;
  for (const Pose& g : goals)
    at_goal = at_goal || ((T.translation() - g.translation()).norm() <= config.position_tolerance + 1e-9 &&
                          Eigen::AngleAxisd(T.linear().transpose() * g.linear()).angle() <= config.angle_tolerance_deg * M_PI / 180 + 1e-9);
  EXPECT_TRUE(at_goal);
  const JointLimits& L = chain_.limits();
  EXPECT_TRUE((detour->array() >= L.q_min.array() + config.limit_margin - 1e-6).all());
  EXPECT_TRUE((detour->array() <= L.q_max.array() - config.limit_margin + 1e-6).all());
  EXPECT_GT((*detour - stall).cwiseAbs().maxCoeff(), 1.0);  // another branch, not a nudge
  // Between checks the same configuration; on the way (not yet within arrive_rad) still it.
  EXPECT_EQ(*guide.update(9.1, stall, goals, obstacles_), *detour);
  const Vec7 halfway = 0.5 * (stall + *detour);
  const std::optional<Vec7> still = guide.update(9.3, halfway, goals, obstacles_);
  ASSERT_TRUE(still);
  EXPECT_LT((*still - *detour).norm(), 0.05);
  // Within arrive_rad of it: the pose goals again.
  const Vec7 near = *detour + Vec7::Constant(0.5 * config.arrive_rad);
  EXPECT_FALSE(guide.update(9.6, near, goals, obstacles_));
  EXPECT_EQ(guide.detours(), 1);
}

// In its own thread (the real robot's loop) the guide finds the same detour: update() returns at once
// with the pose goals, and the detour from the first update after the check finished.
TEST_F(Guide, InItsOwnThreadItFindsTheSameDetourWithoutBlockingUpdate) {
  Vec7 stall;
  stall << 0.197071446, 0.0924254866, -0.198693817, -2.89178089, -0.0390785047, 3.56188132, 0.701615615;
  const std::vector<Pose> goals{
      pose({0.00740611858, 0.0170794958, 0.999826705, 0.448827619, -0.0116570224, -0.999784713, 0.0171651267,
            -0.00112034885, 0.999904627, -0.0117821293, -0.00720542807, 0.165848421})};
  BranchGuide inline_guide(chain_, collision_, {}, 0.15, 0.05);
  const std::optional<Vec7> expected = inline_guide.update(9.0, stall, goals, obstacles_);
  ASSERT_TRUE(expected);
  BranchGuide guide(chain_, collision_, {}, 0.15, 0.05);
  guide.setAsync();
  EXPECT_FALSE(guide.update(9.0, stall, goals, obstacles_));  // the check just started
  std::optional<Vec7> detour;
  for (int k = 1; k < 20000 && !detour; ++k) {
    detour = guide.update(9.0 + 0.001 * k, stall, goals, obstacles_);
    if (!detour) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_TRUE(detour);
  EXPECT_EQ(*detour, *expected);
  EXPECT_EQ(guide.detours(), 1);
}

// The arm held where it is, its error to a goal IK reaches from there unchanged: after stall_s the guide
// heads for a configuration at the goal; an arm that gets closer, or that is within the tolerance, is left alone.
TEST_F(Guide, PoseGoalsTheArmStopsGettingCloserToSendItToAConfigurationAtAGoal) {
  BranchGuideConfig config;
  Vec7 q_goal = pandaHome();
  q_goal[0] += 0.4;
  q_goal[3] += 0.3;
  const std::vector<Pose> goals{chain_.tipPose(q_goal)};
  BranchGuide held(chain_, collision_, config, 0.15, 0.05);
  std::optional<Vec7> detour;
  double detour_at = -1;
  for (double t = 0; t < 3 && !detour; t += 0.01) {
    detour = held.update(t, pandaHome(), goals, obstacles_);
    if (detour) detour_at = t;
  }
  ASSERT_TRUE(detour);
  EXPECT_NEAR(detour_at, config.stall_s, 0.02);
  EXPECT_EQ(held.stalls(), 1);
  EXPECT_EQ(held.detours(), 1);
  const Pose T = chain_.tipPose(*detour);
  EXPECT_LE((T.translation() - goals[0].translation()).norm(), config.position_tolerance + 1e-9);
  EXPECT_LE(Eigen::AngleAxisd(T.linear().transpose() * goals[0].linear()).angle(), config.angle_tolerance_deg * M_PI / 180 + 1e-9);

  BranchGuide moving(chain_, collision_, config, 0.15, 0.05);
  for (double t = 0; t < 6; t += 0.01) {
    const double s = std::min(1.0, t / 5);
    EXPECT_FALSE(moving.update(t, pandaHome() + s * (q_goal - pandaHome()), goals, obstacles_)) << t;
  }
  EXPECT_EQ(moving.stalls(), 0);

  // The goal moving away from the held arm (a turning object): the watch starts over, no stall.
  BranchGuide receding(chain_, collision_, config, 0.15, 0.05);
  for (double t = 0; t < 4; t += 0.01) {
    const Vec7 q_at = pandaHome() + (0.3 + 0.25 * t) * (q_goal - pandaHome());
    EXPECT_FALSE(receding.update(t, pandaHome(), {chain_.tipPose(q_at)}, obstacles_)) << t;
  }
  EXPECT_EQ(receding.stalls(), 0);

  Vec7 close = q_goal;
  close[6] += 0.1;  // 5.7 degrees off
  BranchGuide arrived(chain_, collision_, config, 0.15, 0.05);
  for (double t = 0; t < 5; t += 0.01) EXPECT_FALSE(arrived.update(t, close, goals, obstacles_));
  EXPECT_EQ(arrived.stalls(), 0);
}

// In its own thread the stall is kept until a check can take it: the held arm gets its detour there too.
TEST_F(Guide, InItsOwnThreadAStallWaitsForTheNextCheck) {
  Vec7 q_goal = pandaHome();
  q_goal[0] += 0.4;
  q_goal[3] += 0.3;
  const std::vector<Pose> goals{chain_.tipPose(q_goal)};
  BranchGuide guide(chain_, collision_, {}, 0.15, 0.05);
  guide.setAsync();
  std::optional<Vec7> detour;
  for (int k = 0; k < 20000 && !detour; ++k) {
    detour = guide.update(0.001 * k, pandaHome(), goals, obstacles_);
    if (!detour) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  ASSERT_TRUE(detour);
  EXPECT_EQ(guide.stalls(), 1);
  EXPECT_EQ(guide.detours(), 1);
  EXPECT_LE((chain_.tipPose(*detour).translation() - goals[0].translation()).norm(), BranchGuideConfig{}.position_tolerance + 1e-9);
}

// Recorded at the first detour of location_banana_right_below, mpc-goalset, seed 2, oracle (at 4fee92f with
// the open gripper's clearance alone): the arm above the hand, the goal the banana's far-side standoff (both
// flips), the camera's view of the hand between. Every nearby detour's joint line crosses the view, where
// the MPC held 0.32 rad short for 2 s; with line_check the guide sends the arm home first.
class GuideAboveTheHand : public Guide {
 protected:
  GuideAboveTheHand() {
    q_ << -2.0349596, -0.776432693, 1.19084274, -2.58065169, -0.580804379, 3.48453898, 1.97267128;
    goals_ = {pose({0.376472339, 0.814990449, 0.440521448, 0.459224361, -0.214543419, -0.385882183, 0.897254737,
                    -0.51702292, 0.901243419, -0.432302567, 0.0295768694, 0.316201134}),
              pose({-0.376472339, -0.814990449, 0.440521448, 0.459224361, 0.214543419, 0.385882183, 0.897254737,
                    -0.51702292, -0.901243419, 0.432302567, 0.0295768694, 0.316201134})};
    HandObstacle hand{Eigen::Vector3d(0.550110015, -0.303041883, 0.295307724), 0.07};
    hand.addCapsule({Eigen::Vector3d(0.550110015, -0.303041883, 0.295307724), Eigen::Vector3d(0.418606975, -0.293607772, 0.325397916), 0.03});
    hand.addCapsule({Eigen::Vector3d(0.550110015, -0.303041883, 0.295307724), Eigen::Vector3d(0.477735192, -0.222359005, 0.295520587), 0.025});
    hand.addCapsule({Eigen::Vector3d(0.595297682, -0.300303313, 0.284593836), Eigen::Vector3d(0.862124854, -0.298767293, 0.289627283), 0.045});
    obstacles_.hand = hand;
    obstacles_.camera = Eigen::Vector3d(0.1, -1.1, 0.9);
  }
  // The guide's first detour from q_ (the pose goals stalled there: the arm does not move).
  std::optional<Vec7> firstDetour(const BranchGuideConfig& config) {
    BranchGuide guide(chain_, collision_, config, 0.15, 0.05);
    guide.setWaypoint(pandaHome());
    for (int k = 0; k <= 400; ++k)
      if (std::optional<Vec7> d = guide.update(0.01 * k, q_, goals_, obstacles_)) return d;
    return std::nullopt;
  }
  Vec7 q_;
  std::vector<Pose> goals_;
};

TEST_F(GuideAboveTheHand, WithTheLineCheckADetourWhoseWayCrossesTheCamerasViewGoesByHome) {
  BranchGuideConfig checked;
  checked.line_check = true;
  const std::optional<Vec7> detour = firstDetour(checked);
  ASSERT_TRUE(detour);
  EXPECT_TRUE(detour->isApprox(pandaHome())) << detour->transpose();
  const BranchGuideConfig direct;  // the default: the nearest detour, whatever its line
  const std::optional<Vec7> straight = firstDetour(direct);
  ASSERT_TRUE(straight);
  EXPECT_FALSE(straight->isApprox(pandaHome()));
  EXPECT_LE((chain_.tipPose(*straight).translation() - goals_[0].translation()).norm(), direct.position_tolerance + 1e-9);
}

TEST_F(Guide, AGoalOutOfReachIsReportedOncePerCheck) {
  BranchGuide guide(chain_, collision_, {}, 0.15, 0.05);
  Pose far = chain_.tipPose(pandaHome());
  far.translation() = Eigen::Vector3d(1.4, 0, 0.3);
  EXPECT_FALSE(guide.update(0.0, pandaHome(), {far}, obstacles_));
  EXPECT_TRUE(guide.unreachable());
  EXPECT_FALSE(guide.update(0.1, pandaHome(), {far}, obstacles_));
  EXPECT_FALSE(guide.unreachable());  // no check in between
  guide.update(0.25, pandaHome(), {far}, obstacles_);
  EXPECT_TRUE(guide.unreachable());
}

TEST_F(Guide, DisabledItLeavesEveryGoalToTheMpc) {
  BranchGuideConfig config;
  config.enabled = false;
  BranchGuide guide(chain_, collision_, config, 0.15, 0.05);
  Pose far = chain_.tipPose(pandaHome());
  far.translation() = Eigen::Vector3d(1.4, 0, 0.3);
  EXPECT_FALSE(guide.update(0.0, pandaHome(), {far}, obstacles_));
  EXPECT_FALSE(guide.unreachable());
}

}  // namespace
}  // namespace handover
