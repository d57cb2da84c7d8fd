// RMPflow (the baseline's motion as Yang et al. 2021 built it) on the mock robot: it converges to a TCP pose,
// goes around the hand sphere in its way, keeps the arm's spheres off the table under a low goal, and stays
// inside the joint limits.
#include <gtest/gtest.h>

#include "controller/collision/obstacles.h"
#include "controller/motion/rmpflow_policy.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

struct Drive {
  double reached_at = -1;      // s: within 1 cm and 5 degrees
  double min_hand_gap = 1e9;   // m, any robot sphere to the hand sphere's surface
  double min_table_gap = 1e9;  // m, any robot sphere to the table top
  double min_limit_gap = 1e9;  // rad, any joint to its limits
};

class Rmpflow : public ::testing::Test {
 protected:
  Rmpflow()
      : chain_(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")),
        collision_(CollisionModel::fromYamlFile(kScenes + "/panda/collision_spheres.yaml", chain_)) {}

  // The policy knows `obstacles`; the gaps are measured to `measured` (by default the same).
  Drive drive(const Pose& goal, const MotionObstacles& obstacles, double seconds, const MotionObstacles* measured = nullptr) {
    const MotionObstacles& m = measured ? *measured : obstacles;
    MockRobot robot(chain_, pandaHome());
    robot.configure();
    robot.activate();
    RmpflowPolicy policy(chain_, collision_, {}, {}, pandaHome(), robot.period());
    RobotState s;
    robot.read(s);
    policy.reset(s);
    MotionRequest request;
    request.kind = MotionRequest::Kind::kPoseGoals;
    request.tcp_goals = {goal};
    Drive out;
    std::vector<Pose> frames;
    std::vector<Eigen::Vector4d> spheres;
    const JointLimits& L = chain_.limits();
    for (int k = 0; k * robot.period() < seconds; ++k) {
      robot.read(s);
      const Pose T = chain_.tipPose(s.q);
      if (out.reached_at < 0 && (T.translation() - goal.translation()).norm() < 0.01 &&
          Eigen::AngleAxisd(T.linear().transpose() * goal.linear()).angle() < 5 * M_PI / 180)
        out.reached_at = s.time;
      if (k % 10 == 0) {
        chain_.forward(s.q, frames);
        collision_.place(frames, spheres);
        for (const Eigen::Vector4d& p : spheres) {
          if (m.hand)
            out.min_hand_gap = std::min(out.min_hand_gap, (p.head<3>() - m.hand->centre).norm() - m.hand->radius - p[3]);
          if (m.table) out.min_table_gap = std::min(out.min_table_gap, signedDistance(*m.table, p.head<3>()) - p[3]);
        }
        out.min_limit_gap = std::min({out.min_limit_gap, (s.q - L.q_min).minCoeff(), (L.q_max - s.q).minCoeff()});
      }
      EXPECT_EQ(robot.write(policy.update(s, request, obstacles)), ReturnType::kOk) << robot.lastError();
    }
    return out;
  }

  KinematicChain chain_;
  CollisionModel collision_;
};

TEST_F(Rmpflow, ConvergesToATurnedPose) {
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() += Eigen::Vector3d(0.25, 0.15, -0.15);
  goal.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix() * goal.linear();
  const Drive r = drive(goal, {}, 6.0);
  EXPECT_GT(r.reached_at, 0.5);
  EXPECT_LT(r.reached_at, 4.0);
  std::printf("reached in %.2f s\n", r.reached_at);
}

TEST_F(Rmpflow, GoesAroundTheHandSphereInItsWay) {
  Pose goal = chain_.tipPose(pandaHome());
  const Eigen::Vector3d start = goal.translation();
  goal.translation() += Eigen::Vector3d(0.3, 0.0, -0.1);
  MotionObstacles obstacles;
  obstacles.hand = HandObstacle{0.5 * (start + goal.translation()), 0.06};  // on the straight line
  const Drive with = drive(goal, obstacles, 8.0);
  EXPECT_GT(with.min_hand_gap, 0.0);
  EXPECT_GT(with.reached_at, 0.0);
  // Without the hand known, the arm goes straight through that place.
  const Drive without = drive(goal, {}, 8.0, &obstacles);
  EXPECT_LT(without.min_hand_gap, -0.03);
  std::printf("hand gap %.3f m, reached in %.2f s (without the hand: gap %.3f m, %.2f s)\n", with.min_hand_gap,
              with.reached_at, without.min_hand_gap, without.reached_at);
}

TEST_F(Rmpflow, KeepsTheArmOffTheTableUnderALowGoal) {
  Pose goal = chain_.tipPose(pandaHome());
  goal.translation() = Eigen::Vector3d(0.55, -0.1, -0.03);  // TCP 3 cm into the table: the arm must stop above it
  MotionObstacles obstacles;
  obstacles.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  const Drive r = drive(goal, obstacles, 6.0);
  EXPECT_GT(r.min_table_gap, 0.0);
  const Drive blind = drive(goal, {}, 6.0, &obstacles);
  EXPECT_LT(blind.min_table_gap, 0.0);  // without the table leaves the hand's spheres go into it
  std::printf("without the table: gap %.3f m\n", blind.min_table_gap);
  EXPECT_GT(r.min_limit_gap, 0.0);
  std::printf("table gap %.3f m, limit gap %.3f rad\n", r.min_table_gap, r.min_limit_gap);
}

}  // namespace
}  // namespace handover
