// The scripted human's palm trajectory, as a pure function of time and triggers.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/human_motion.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

Scenario scenario(const std::string& extra) {
  return loadScenarioText("object: pepper_bottle\nlocation: center\n" + extra, "motion test", kScenes);
}

Eigen::Vector3d velocity(const HumanMotion& m, double t, double h = 1e-4) {
  return (m.T_world_palm(t + h).translation() - m.T_world_palm(t - h).translation()) / (2 * h);
}

TEST(MinimumJerk, EndsAtRestAndIsSymmetric) {
  EXPECT_EQ(minimumJerk(-1), 0);
  EXPECT_EQ(minimumJerk(0), 0);
  EXPECT_EQ(minimumJerk(1), 1);
  EXPECT_EQ(minimumJerk(2), 1);
  EXPECT_NEAR(minimumJerk(0.5), 0.5, 1e-15);
  const double h = 1e-4;  // the slope over h is about 10 h^2 at both ends
  EXPECT_NEAR((minimumJerk(h) - minimumJerk(0)) / h, 0, 2e-7);
  EXPECT_NEAR((minimumJerk(1) - minimumJerk(1 - h)) / h, 0, 2e-7);
  EXPECT_NEAR((minimumJerk(0.5 + h) - minimumJerk(0.5 - h)) / (2 * h), 1.875, 1e-6);  // peak speed
}

TEST(HumanMotion, ApproachesFromRestToTheHandoverPoseWithMinimumJerk) {
  const Scenario s = scenario("tremor_m: 0\napproach: {start_s: 0.5, duration_s: 1.5}\n");
  const HumanMotion m(s);
  EXPECT_TRUE(m.T_world_palm(0).translation().isApprox(s.rest_position, 1e-12));
  EXPECT_TRUE(m.T_world_palm(0.5).translation().isApprox(s.rest_position, 1e-12));
  EXPECT_NEAR(m.handoverPoseTime(), 2.0, 1e-12);
  EXPECT_LT((m.T_world_palm(2.0).translation() - s.hand_position).norm(), 1e-12);
  EXPECT_TRUE(m.T_world_palm(1.3).linear().isApprox(s.R_world_palm));
  EXPECT_LT(velocity(m, 2.0 + 1e-3).norm(), 1e-6);
  const double distance = (s.hand_position - s.rest_position).norm();
  EXPECT_NEAR(velocity(m, 1.25).norm(), 1.875 * distance / 1.5, 1e-6);
  // Holds still afterwards (no tremor).
  EXPECT_LT((m.T_world_palm(30.0).translation() - s.hand_position).norm(), 1e-12);
}

TEST(HumanMotion, TremorStaysWithinItsAmplitudeAndFollowsTheSeed) {
  const Scenario s = scenario("tremor_m: 0.002\nseed: 3\n");
  const HumanMotion a(s), b(s);
  Scenario s2 = s;
  s2.seed = 4;
  const HumanMotion c(s2);
  double peak = 0, differs = 0;
  for (double t = 2; t < 22; t += 0.01) {
    const Eigen::Vector3d d = a.T_world_palm(t).translation() - s.hand_position;
    peak = std::max(peak, d.cwiseAbs().maxCoeff());
    EXPECT_EQ(a.T_world_palm(t).translation(), b.T_world_palm(t).translation());
    differs = std::max(differs, (c.T_world_palm(t).translation() - a.T_world_palm(t).translation()).norm());
  }
  EXPECT_LE(peak, 0.002 + 1e-12);
  EXPECT_GT(peak, 0.001);  // it does tremble
  EXPECT_GT(differs, 1e-4);
}

TEST(HumanMotion, RotatesTheObjectAboutItsStandingAxis) {
  const Scenario s = scenario("tremor_m: 0\nrotate_deg: 45\nrotate_duration_s: 1.0\n");
  HumanMotion m(s);
  const Pose T_palm_object = s.holdingWay().T_object_palm().inverse();
  const Pose before = m.T_world_palm(3.0) * T_palm_object;
  EXPECT_FALSE(m.rotationStarted());
  m.startRotation(3.0);
  m.startRotation(3.5);  // later triggers are ignored
  EXPECT_EQ(m.rotationStart(), 3.0);
  const Pose after = m.T_world_palm(4.0) * T_palm_object;
  const Eigen::AngleAxisd turn(after.linear() * before.linear().transpose());
  EXPECT_NEAR(turn.angle() * 180 / M_PI, 45, 1e-9);
  EXPECT_NEAR(std::abs(turn.axis().dot(before.linear().col(2))), 1, 1e-9);  // the bottle's standing axis
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-12);    // about the object's origin
  EXPECT_NEAR(Eigen::AngleAxisd((m.T_world_palm(3.5) * T_palm_object).linear() * before.linear().transpose()).angle() * 180 / M_PI,
              22.5, 1e-9);
}

TEST(HumanMotion, PushWithdrawAndRetreat) {
  const Scenario s = scenario("tremor_m: 0\npush: {distance_m: 0.03, duration_s: 0.3}\nwithdraw: {at_s: 5.0, duration_s: 1.0}\n");
  HumanMotion m(s);
  m.startPush(2.0, Eigen::Vector3d(-2, 0, 0));
  EXPECT_TRUE(m.T_world_palm(2.3).translation().isApprox(s.hand_position + Eigen::Vector3d(-0.03, 0, 0), 1e-12));
  EXPECT_LT((m.T_world_palm(6.0).translation() - s.rest_position).norm(), 1e-12);  // withdrawn
  const Scenario s2 = scenario("tremor_m: 0\nretreat: {delay_s: 0.3, duration_s: 1.0}\n");
  HumanMotion r(s2);
  r.startRetreat(3.0);
  EXPECT_LT((r.T_world_palm(3.3).translation() - s2.hand_position).norm(), 1e-12);
  // First backed off 8 cm against the palm normal (away from the object), then to rest.
  const Eigen::Vector3d backed = r.T_world_palm(3.6).translation() - s2.hand_position;
  EXPECT_NEAR(backed.dot(-s2.R_world_palm.col(2)), 0.08, 1e-9);
  EXPECT_NEAR((backed + 0.08 * s2.R_world_palm.col(2)).norm(), 0, 1e-9);
  EXPECT_LT((r.T_world_palm(4.3).translation() - s2.rest_position).norm(), 1e-12);
  // Told where the gripper is, it also steps 5 cm aside from it, horizontally.
  HumanMotion a(s2);
  a.startRetreat(3.0, Eigen::Vector3d(0, -2, 0.5));
  const Eigen::Vector3d aside = a.T_world_palm(3.6).translation() - s2.hand_position;
  EXPECT_TRUE(aside.isApprox(-0.08 * s2.R_world_palm.col(2) + Eigen::Vector3d(0, -0.05, 0), 1e-9)) << aside.transpose();
  EXPECT_LT((a.T_world_palm(4.3).translation() - s2.rest_position).norm(), 1e-12);
  // Letting go while a scripted withdrawal is under way does not move the hand onto another path.
  HumanMotion w(s);
  const Eigen::Vector3d before = w.T_world_palm(5.5).translation();
  w.startRetreat(5.4, Eigen::Vector3d(0, -1, 0));
  EXPECT_LT((w.T_world_palm(5.5).translation() - before).norm(), 1e-12);
}

// From the left place the rest pose is 0.5 m back toward the body and 0.5 m to the side; leaving on the
// diagonal, the fingers swept through the arm of a robot that had reached for the object (measured:
// link5 at x 0.68, y 0.02). The hand pulls back toward the body before it moves sideways.
TEST(HumanMotion, RetreatPullsBackTowardTheBodyBeforeMovingSideways) {
  const Scenario s = loadScenarioText("object: pepper_bottle\nholding: cap\nlocation: left\ntremor_m: 0\n", "motion test", kScenes);
  HumanMotion m(s);
  m.startRetreat(3.0);  // retreat from 3.3 s to 4.3 s
  const Eigen::Vector3d toward_body = Eigen::Vector3d(s.body.shoulder.x(), s.body.shoulder.y(), 0).normalized();
  const Eigen::Vector3d out = s.hand_position - s.rest_position;
  const double back = -toward_body.dot(out), sideways = (out - toward_body * toward_body.dot(out)).norm();
  ASSERT_GT(back, 0.4);
  ASSERT_GT(sideways, 0.4);
  double most_sideways_while_near = 0;
  for (double t = 3.3; t <= 4.3; t += 0.001) {
    const Eigen::Vector3d d = m.T_world_palm(t).translation() - s.hand_position;
    const double pulled = toward_body.dot(d), aside = (d - toward_body * pulled).cwiseProduct(Eigen::Vector3d(1, 1, 0)).norm();
    if (pulled < 0.95 * back) most_sideways_while_near = std::max(most_sideways_while_near, aside);
  }
  EXPECT_LT(most_sideways_while_near, 0.03);
  EXPECT_LT((m.T_world_palm(4.3).translation() - s.rest_position).norm(), 1e-12);
  EXPECT_LT(velocity(m, 4.3 - 1e-3).norm(), 0.01);  // arrives at rest
}

}  // namespace
}  // namespace handover
