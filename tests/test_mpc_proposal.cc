// The MPC with a straight-line proposal evaluated as one particle: it starts from rest toward goals that
// random joint noise alone does not find (a goal at the current orientation), and stays deterministic.
#include <gtest/gtest.h>

#include "controller/common/scenes_dir.h"
#include "controller/collision/collision_model.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"
#include "controller/motion/line_proposal.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

struct Reach {
  double within_3cm = -1, within_1cm_5deg = -1;
  std::vector<Vec7> trajectory;
};

Reach reach(const Pose& goal, bool with_proposal, double seconds = 5.0) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain);
  Mppi mppi(chain, collision, MppiConfig{});
  MockRobot robot(chain, pandaHome());
  robot.configure();
  robot.activate();
  MpcController mpc(mppi, chain.limits(), robot.period());
  if (with_proposal) mpc.setProposer(lineProposer(chain, mppi.config().dt));
  RobotState s;
  robot.read(s);
  mpc.reset(s);
  MpcGoals goals;
  goals.tcp_goals = {goal};
  goals.table = BoxObstacle{{0.35, 0, -0.025}, {0.5, 0.6, 0.025}};
  Reach r;
  for (int k = 0; k * robot.period() < seconds; ++k) {
    robot.read(s);
    const double e = (s.O_T_EE.translation() - goal.translation()).norm();
    const double a = Eigen::AngleAxisd(s.O_T_EE.linear().transpose() * goal.linear()).angle();
    if (r.within_3cm < 0 && e < 0.03) r.within_3cm = s.time;
    if (r.within_1cm_5deg < 0 && e < 0.01 && a < 5 * M_PI / 180) r.within_1cm_5deg = s.time;
    EXPECT_EQ(robot.write(mpc.update(goals)), ReturnType::kOk) << robot.lastError();
    if (k % 50 == 0) r.trajectory.push_back(s.q);
  }
  return r;
}

Pose homeTcpMovedBy(const Eigen::Vector3d& d) {
  Pose T = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf").tipPose(pandaHome());
  T.translation() += d;
  return T;
}

TEST(MpcProposal, ReachesTranslationOnlyGoalsFromRest) {
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.25, 0.03, 0.06), Eigen::Vector3d(0.14, 0.2, -0.14), Eigen::Vector3d(0.1, -0.25, -0.2)}) {
    const Reach with = reach(homeTcpMovedBy(d), true);
    EXPECT_GT(with.within_1cm_5deg, 0) << d.transpose();
    EXPECT_LT(with.within_1cm_5deg, 3.0) << d.transpose();
    std::printf("goal moved %.2f m: within 1 cm and 5 deg after %.2f s\n", d.norm(), with.within_1cm_5deg);
  }
  // Without it the plan never leaves rest: every random joint motion turns the TCP, and the rotation
  // cost outweighs the position gained (why the proposal is there).
  const Reach without = reach(homeTcpMovedBy({0.25, 0.03, 0.06}), false, 3.0);
  EXPECT_LT(without.within_3cm, 0);
}

TEST(MpcProposal, StaysDeterministic) {
  const Pose goal = homeTcpMovedBy({0.2, -0.1, -0.1});
  const Reach a = reach(goal, true, 1.5), b = reach(goal, true, 1.5);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory[i], b.trajectory[i]) << i;
}

TEST(MpcProposal, AnEmptyProposalChangesNothingAndAWrongLengthIsRefused) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  const CollisionModel collision = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain);
  MpcGoals goals;
  goals.tcp_goals = {homeTcpMovedBy({0.1, 0.1, 0.0})};
  goals.tcp_goals[0].linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix() * goals.tcp_goals[0].linear();
  Mppi a(chain, collision, MppiConfig{}), b(chain, collision, MppiConfig{});
  b.propose({});
  for (int i = 0; i < 3; ++i) {
    a.iterate(pandaHome(), Vec7::Zero(), goals);
    b.iterate(pandaHome(), Vec7::Zero(), goals);
  }
  ASSERT_EQ(a.mean().size(), b.mean().size());
  for (size_t t = 0; t < a.mean().size(); ++t) EXPECT_EQ(a.mean()[t], b.mean()[t]);
  EXPECT_THROW(a.propose(std::vector<Vec7>(3, Vec7::Zero())), std::invalid_argument);
}

}  // namespace
}  // namespace handover
