// The MPC driving robots through the robot interface: the mock, and the MuJoCo Panda.
#include <gtest/gtest.h>

#include "controller/common/scenes_dir.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/motion/line_proposal.h"
#include "controller/robot/mock_robot.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/scene_obstacles.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

class MpcClosedLoopTest : public ::testing::Test {
 protected:
  MpcClosedLoopTest() {
    goal_ = chain_.tipPose(pandaHome());
    goal_.translation() += Eigen::Vector3d(0.25, 0.2, -0.15);
    goal_.linear() = goal_.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    goals_.tcp_goals = {goal_};
    goals_.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  }

  // Runs until the TCP is within 1 cm and 5 degrees of the goal; returns the time taken, or -1.
  // `tcp` gives the true TCP pose; `step` advances the world one period.
  double reach(RobotHardware& robot, const std::function<Pose(const RobotState&)>& tcp, const std::function<void()>& step) {
    Mppi mppi(chain_, collision_, MppiConfig{});
    MpcController controller(mppi, chain_.limits(), robot.period());
    RobotState s;
    EXPECT_EQ(robot.read(s), ReturnType::kOk);
    controller.reset(s);
    const JointLimits& L = chain_.limits();
    for (double t = 0; t < 5.0; t += robot.period()) {
      robot.read(s);
      EXPECT_TRUE((s.q.array() >= L.q_min.array()).all() && (s.q.array() <= L.q_max.array()).all());
      EXPECT_TRUE((s.dq.cwiseAbs().array() <= L.dq_max.array() * 1.02).all());
      const Pose T = tcp(s);
      if ((T.translation() - goal_.translation()).norm() < 0.01 &&
          Eigen::AngleAxisd(T.linear().transpose() * goal_.linear()).angle() < 5 * M_PI / 180)
        return t;
      const ReturnType r = robot.write(controller.update(goals_));
      EXPECT_EQ(r, ReturnType::kOk) << robot.lastError();
      if (r != ReturnType::kOk) return -1;
      step();
    }
    return -1;
  }

  KinematicChain chain_ = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  CollisionModel collision_ = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain_);
  Pose goal_;
  MpcGoals goals_;
};

TEST_F(MpcClosedLoopTest, MockRobotReachesAPoseFromHomeWithinFiveSeconds) {
  MockRobot robot(chain_, pandaHome());
  robot.configure();
  robot.activate();
  const double t = reach(robot, [](const RobotState& s) { return s.O_T_EE; }, [] {});
  std::printf("mock robot: reached after %.2f s\n", t);
  EXPECT_GT(t, 0.0);
}

TEST_F(MpcClosedLoopTest, SimRobotReachesAPoseFromHomeWithinFiveSeconds) {
  SceneConfig config;
  config.scenes_dir = kScenes;
  auto world = World::fromXml(buildSceneMjcf(config), "scene");
  // The obstacle the MPC sees is the scene's own table, and it is the one the tests use elsewhere.
  const BoxObstacle table = boxObstacleFromGeom(*world, "table_top");
  EXPECT_TRUE(table.centre.isApprox(goals_.table->centre) && table.half_extents.isApprox(goals_.table->half_extents));
  goals_.table = table;
  SimRobot robot(*world, chain_);
  robot.configure();
  robot.activate();
  const double t = reach(robot, [&](const RobotState&) { return robot.tcpPoseTruth(); }, [&] { world->step(); });
  std::printf("SimRobot: reached after %.2f s\n", t);
  EXPECT_GT(t, 0.0);
}

}  // namespace
}  // namespace handover

namespace handover {
namespace {

TEST_F(MpcClosedLoopTest, AvoidsAHandSphereOnTheStraightPath) {
  MockRobot robot(chain_, pandaHome());
  robot.configure();
  robot.activate();
  const Eigen::Vector3d start = chain_.tipPose(pandaHome()).translation();
  const Eigen::Vector3d mid = start + 0.4 * (goal_.translation() - start);  // on the segment, clear of the goal
  goals_.hand = HandObstacle{mid, 0.05};
  Mppi mppi(chain_, collision_, MppiConfig{});
  MpcController controller(mppi, chain_.limits(), robot.period());
  controller.setProposer(lineProposer(chain_, mppi.config().dt));  // as the episodes run it
  RobotState s;
  robot.read(s);
  controller.reset(s);
  RolloutKinematics kin(chain_, collision_);
  auto k = std::make_unique<StepKinematics<double>>();
  double min_clearance = 1e9, final_error = 1e9;
  for (double t = 0; t < 6.0; t += robot.period()) {
    robot.read(s);
    for (int j = 0; j < kDof; ++j) k->q[j] = s.q[j];
    kin.compute(*k);
    for (size_t l = 0; l < collision_.links.size(); ++l) kin.needSpheres(*k, static_cast<int>(l));
    for (int i = 0; i < kin.numSpheres(); ++i) {
      const Eigen::Vector3d c(k->sphere[i][0], k->sphere[i][1], k->sphere[i][2]);
      min_clearance = std::min(min_clearance, (c - mid).norm() - 0.05 - kin.radius<double>(i));
    }
    final_error = (s.O_T_EE.translation() - goal_.translation()).norm();
    ASSERT_EQ(robot.write(controller.update(goals_)), ReturnType::kOk) << robot.lastError();
  }
  std::printf("hand on the path: min clearance %.3f m, final TCP error %.4f m\n", min_clearance, final_error);
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_LT(final_error, 0.01);  // and it settles at the goal (without the line proposal it stalled beside the hand)
}

}  // namespace
}  // namespace handover
