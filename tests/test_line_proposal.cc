// The MPC's line proposal: rolled out like the MPC rolls out its particles, it heads for the goal along a
// straight line without turning the TCP away from the goal orientation, inside the acceleration limits.
#include <gtest/gtest.h>

#include "controller/mpc/mpc_config.h"
#include "controller/robot/panda_constants.h"
#include "controller/motion/line_proposal.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

TEST(LineProposal, HeadsStraightForATranslationOnlyGoal) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const std::vector<double> dt = MppiConfig{}.dt;
  Pose goal = chain.tipPose(pandaHome());
  const Eigen::Vector3d start = goal.translation();
  goal.translation() += Eigen::Vector3d(0.25, 0.03, 0.06);
  const std::vector<Vec7> a = lineProposal(chain, pandaHome(), Vec7::Zero(), goal, dt);
  ASSERT_EQ(a.size(), dt.size());
  Vec7 q = pandaHome(), dq = Vec7::Zero();
  double max_off_line = 0, max_angle = 0;
  const Eigen::Vector3d dir = (goal.translation() - start).normalized();
  for (size_t t = 0; t < dt.size(); ++t) {
    EXPECT_TRUE((a[t].cwiseAbs().array() <= 0.5 * chain.limits().ddq_max.array() + 1e-12).all());
    dq += a[t] * dt[t];
    q += dq * dt[t];
    const Pose T = chain.tipPose(q);
    const Eigen::Vector3d d = T.translation() - start;
    max_off_line = std::max(max_off_line, (d - d.dot(dir) * dir).norm());
    max_angle = std::max(max_angle, Eigen::AngleAxisd(T.linear().transpose() * goal.linear()).angle());
  }
  const double remaining = (chain.tipPose(q).translation() - goal.translation()).norm();
  EXPECT_LT(remaining, 0.05) << "over the 1.95 s horizon it covers most of the 0.26 m";
  EXPECT_LT(max_off_line, 0.015);
  EXPECT_LT(max_angle, 0.05);
  std::printf("after the horizon: %.1f mm to go, %.1f mm off the line, %.2f deg turned\n", 1000 * remaining,
              1000 * max_off_line, max_angle * 180 / M_PI);
}

}  // namespace
}  // namespace handover
