// The baseline's reactive motion and the straight lines every method's Grasp uses, on the mock robot.
#include <gtest/gtest.h>

#include "controller/motion/reactive_policy.h"
#include "controller/robot/mock_robot.h"
#include "controller/robot/panda_constants.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

struct Drive {
  double final_position = 0, final_angle = 0, max_deviation = 0, max_speed = 0, time_to_reach = -1;
  double min_to_probe = 1e9;  // closest approach of the TCP to `probe`
  int rejected = 0;
};

Drive drive(const MotionRequest& request, const MotionObstacles& obstacles, double seconds,
            const Eigen::Vector3d& probe = Eigen::Vector3d::Zero(), const ReactiveConfig& config = {},
            const Vec7& q_start = pandaHome()) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  MockRobot robot(chain, q_start);
  robot.configure();
  robot.activate();
  ReactivePolicy policy(chain, config, pandaHome(), robot.period());
  RobotState s;
  robot.read(s);
  policy.reset(s);
  const Eigen::Vector3d start = s.O_T_EE.translation();
  Drive run;
  Eigen::Vector3d last = start;
  for (int k = 0; k * robot.period() < seconds; ++k) {
    robot.read(s);
    if (robot.write(policy.update(s, request, obstacles)) != ReturnType::kOk) ++run.rejected;
    const Eigen::Vector3d p = s.O_T_EE.translation();
    run.max_speed = std::max(run.max_speed, (p - last).norm() / robot.period());
    run.min_to_probe = std::min(run.min_to_probe, (p - probe).norm());
    last = p;
    if (!request.tcp_goals.empty()) {
      const Eigen::Vector3d goal = request.tcp_goals.front().translation();
      const Eigen::Vector3d dir = (goal - start).normalized();
      const Eigen::Vector3d off = (p - start) - (p - start).dot(dir) * dir;
      run.max_deviation = std::max(run.max_deviation, off.norm());
      if (run.time_to_reach < 0 && (p - goal).norm() < 0.005) run.time_to_reach = k * robot.period();
    }
  }
  if (!request.tcp_goals.empty()) {
    run.final_position = (s.O_T_EE.translation() - request.tcp_goals.front().translation()).norm();
    run.final_angle = Eigen::AngleAxisd(s.O_T_EE.linear().transpose() * request.tcp_goals.front().linear()).angle();
  }
  return run;
}

Pose homeTcp() { return KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf").tipPose(pandaHome()); }

TEST(ReactivePolicy, StraightLineReachesTheGoalAtTheLineSpeedWithoutLeavingTheLine) {
  MotionRequest line;
  line.kind = MotionRequest::Kind::kLine;
  Pose goal = homeTcp();
  goal.translation() += Eigen::Vector3d(0.10, 0.03, -0.10);
  line.tcp_goals = {goal};
  const Drive r = drive(line, {}, 3.0);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_LT(r.final_position, 0.001);
  EXPECT_LT(r.final_angle, 0.01);
  EXPECT_LT(r.max_deviation, 0.003) << "a straight line";
  EXPECT_LT(r.max_speed, ReactiveConfig{}.line_speed * 1.05);
  EXPECT_GT(r.time_to_reach, 0);
  std::printf("line 0.145 m: reached in %.2f s, max deviation %.2f mm, peak %.3f m/s\n", r.time_to_reach,
              1000 * r.max_deviation, r.max_speed);
}

// A Grasp line toward a pose this arm configuration cannot reach: the elbow (0.37 rad from its limit at
// the start) would have to go past its limit. Left to the integrator's braking, the stopped elbow's share
// of the motion went missing and the TCP ran off (0.5 m here; on the household towel's line, mpc seed 3,
// oracle, 0.44 m/s sideways into the hand); with the joint locked out of the solve the TCP stops near the
// line instead (measured: 72 mm off the line, 72 mm short of the goal).
TEST(ReactivePolicy, StraightLineTowardAPoseBeyondTheElbowsLimitStopsInsteadOfRunningOff) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  Vec7 q_start;
  q_start << 0.80, 1.49, -1.30, -0.44, -0.20, 1.20, 0.50;  // the towel's line start
  const Pose start = chain.tipPose(q_start);
  MotionRequest line;
  line.kind = MotionRequest::Kind::kLine;
  Pose goal = start;
  goal.linear() = start.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  goal.translation() += 0.12 * goal.linear().col(2);  // along the grasp's approach axis
  line.tcp_goals = {goal};
  const Drive r = drive(line, {}, 4.0, Eigen::Vector3d::Zero(), ReactiveConfig{}, q_start);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_LT(r.max_deviation, 0.1) << "stays near the line (0.52 m before)";
  EXPECT_LT(r.final_position, 0.1);
  EXPECT_LT(r.max_speed, ReactiveConfig{}.line_speed * 1.15);
  std::printf("line beyond the elbow's limit: max deviation %.1f mm, stopped %.1f mm from the goal\n", 1000 * r.max_deviation,
              1000 * r.final_position);
}

TEST(ReactivePolicy, PoseGoalIsReachedWithTheSpeedCapAndItsOrientation) {
  MotionRequest req;
  req.kind = MotionRequest::Kind::kPoseGoals;
  Pose goal = homeTcp();
  goal.translation() = Eigen::Vector3d(0.55, 0.15, 0.35);
  goal.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * goal.linear();
  req.tcp_goals = {goal};
  const Drive r = drive(req, {}, 5.0);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_LT(r.final_position, 0.005);
  EXPECT_LT(r.final_angle, 0.02);
  EXPECT_LT(r.max_speed, ReactiveConfig{}.max_speed * 1.1);
  std::printf("pose 0.34 m + 0.5 rad: within 5 mm after %.2f s, peak %.3f m/s\n", r.time_to_reach, r.max_speed);
}

TEST(ReactivePolicy, KeepsClearOfTheHandSphere) {
  MotionRequest req;
  req.kind = MotionRequest::Kind::kPoseGoals;
  Pose goal = homeTcp();
  goal.translation() += Eigen::Vector3d(0.30, 0, -0.06);  // beyond the repulsion's reach at the end
  req.tcp_goals = {goal};
  MotionObstacles obstacles;
  const Eigen::Vector3d centre = homeTcp().translation() + Eigen::Vector3d(0.12, 0, -0.024);
  obstacles.hand = HandObstacle{centre, 0.05};
  const Drive with = drive(req, obstacles, 4.0, centre);
  const Drive without = drive(req, {}, 4.0, centre);
  EXPECT_LT(without.min_to_probe, 0.05) << "the straight path goes through the sphere";
  EXPECT_GT(with.min_to_probe, 0.05) << "it goes round the hand";
  EXPECT_LT(with.final_position, 0.01);
  std::printf("TCP closest to the hand sphere's centre: %.1f mm with repulsion, %.1f mm without (radius 50)\n",
              1000 * with.min_to_probe, 1000 * without.min_to_probe);
}

TEST(ReactivePolicy, HoldStopsSmoothlyAndJointGoalsAreReached) {
  MotionRequest req;
  req.kind = MotionRequest::Kind::kJointGoal;
  req.q_goal = pandaHome();
  req.q_goal[0] += 0.6;
  req.q_goal[3] += 0.3;
  const KinematicChain chain = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  MockRobot robot(chain, pandaHome());
  robot.configure();
  robot.activate();
  ReactivePolicy policy(chain, {}, pandaHome(), robot.period());
  RobotState s;
  robot.read(s);
  policy.reset(s);
  int rejected = 0;
  for (int k = 0; k < 4000; ++k) {
    robot.read(s);
    if (k == 400) req.kind = MotionRequest::Kind::kHold;  // stop while moving fast...
    if (k == 1400) req.kind = MotionRequest::Kind::kJointGoal;  // ...and carry on
    rejected += robot.write(policy.update(s, req, {})) != ReturnType::kOk;
    if (k == 1399) {
      EXPECT_LT(s.dq.cwiseAbs().maxCoeff(), 1e-3) << "held still";
    }
  }
  EXPECT_EQ(rejected, 0);
  EXPECT_LT((s.q - req.q_goal).cwiseAbs().maxCoeff(), 0.01);
}

}  // namespace
}  // namespace handover
