// What the MPC must do in closed loop beyond reaching a pose: stay inside the joint limits, pick the
// reachable grasp of a goal set, keep to a straight line, keep out of the camera's view of the hand,
// follow a moving target, and repeat itself bit for bit for the same seed (and any thread count).
#include <gtest/gtest.h>

#include "controller/common/scenes_dir.h"
#include "controller/mpc/mpc_controller.h"
#include "controller/robot/mock_robot.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/sim_robot.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

// Every robot period of one closed-loop run.
struct Trace {
  std::vector<Vec7> q, dq;
  std::vector<Pose> tcp;     // true TCP pose
  std::vector<Pose> target;  // the first TCP goal at that time
};

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool near(const Pose& a, const Pose& b, double metres = 0.01, double degrees = 5) {
  return (a.translation() - b.translation()).norm() < metres &&
         Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() < degrees * M_PI / 180;
}

class MpcBehaviourTest : public ::testing::Test {
 protected:
  MpcBehaviourTest() {
    start_ = chain_.tipPose(pandaHome());
    goal_ = start_;
    goal_.translation() += Eigen::Vector3d(0.25, 0.2, -0.15);
    goal_.linear() = goal_.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    goals_.tcp_goals = {goal_};
    goals_.table = BoxObstacle{Eigen::Vector3d(0.35, 0, -0.025), Eigen::Vector3d(0.5, 0.6, 0.025)};
  }

  // Drives `robot` with the MPC for `duration` s. `goals_at(t, goals)` may move the goals; `costs_yaml`
  // overrides cost terms. Every write must be accepted.
  Trace drive(RobotHardware& robot, const std::function<Pose(const RobotState&)>& tcp, const std::function<void()>& step,
              double duration, const MppiConfig& config = {}, const std::string& costs_yaml = "{}",
              const std::function<void(double, MpcGoals&)>& goals_at = nullptr) {
    CostsConfig costs;
    loadConfig(YamlReader::fromString(costs_yaml, "test costs"), costs);
    Mppi mppi(chain_, collision_, config, costs);
    MpcController controller(mppi, chain_.limits(), robot.period());
    RobotState s;
    EXPECT_EQ(robot.read(s), ReturnType::kOk);
    controller.reset(s);
    MpcGoals goals = goals_;
    Trace trace;
    const int periods = static_cast<int>(std::lround(duration / robot.period()));
    for (int i = 0; i < periods; ++i) {
      const double t = i * robot.period();
      if (goals_at) goals_at(t, goals);
      robot.read(s);
      trace.q.push_back(s.q);
      trace.dq.push_back(s.dq);
      trace.tcp.push_back(tcp(s));
      trace.target.push_back(goals.tcp_goals.empty() ? Pose::Identity() : goals.tcp_goals.front());
      const ReturnType r = robot.write(controller.update(goals));
      EXPECT_EQ(r, ReturnType::kOk) << robot.lastError();
      if (r != ReturnType::kOk) break;
      step();
    }
    return trace;
  }
  Trace driveMock(double duration, const MppiConfig& config = {}, const std::string& costs_yaml = "{}",
                  const std::function<void(double, MpcGoals&)>& goals_at = nullptr) {
    MockRobot robot(chain_, pandaHome());
    robot.configure();
    robot.activate();
    return drive(robot, [](const RobotState& s) { return s.O_T_EE; }, [] {}, duration, config, costs_yaml, goals_at);
  }
  // First time the TCP is near `pose`, or -1.
  static double reachedAt(const Trace& trace, const Pose& pose, double period = 0.001) {
    for (size_t i = 0; i < trace.tcp.size(); ++i)
      if (near(trace.tcp[i], pose)) return static_cast<double>(i) * period;
    return -1;
  }

  KinematicChain chain_ = KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf");
  CollisionModel collision_ = CollisionModel::fromYamlFile(collisionSpheresPath(kScenes), chain_);
  Pose start_, goal_;
  MpcGoals goals_;
};

TEST_F(MpcBehaviourTest, SimRobotNeverLeavesItsJointPositionOrVelocityLimits) {
  // A reach to the goal, then a joint-space goal beyond the upper limit of every joint: the MPC must press
  // the arm against its limits without crossing them.
  SceneConfig config;
  config.scenes_dir = kScenes;
  auto world = World::fromXml(buildSceneMjcf(config), "scene");
  SimRobot robot(*world, chain_);
  robot.configure();
  robot.activate();
  const JointLimits& L = chain_.limits();
  const Vec7 beyond = L.q_max + Vec7::Constant(0.3);
  const Trace trace = drive(robot, [&](const RobotState&) { return robot.tcpPoseTruth(); }, [&] { world->step(); }, 7.0,
                            {}, "{}", [&](double t, MpcGoals& g) {
                              if (t < 3.5) return;
                              g.tcp_goals.clear();
                              g.q_goal = beyond;
                            });
  double worst_speed = 0, least_room = 1e9;
  for (size_t i = 0; i < trace.q.size(); ++i)
    for (int j = 0; j < kDof; ++j) {
      ASSERT_GE(trace.q[i][j], L.q_min[j]) << "joint " << j + 1 << " at " << i << " ms";
      ASSERT_LE(trace.q[i][j], L.q_max[j]) << "joint " << j + 1 << " at " << i << " ms";
      ASSERT_LE(std::abs(trace.dq[i][j]), L.dq_max[j]) << "joint " << j + 1 << " at " << i << " ms";
      worst_speed = std::max(worst_speed, std::abs(trace.dq[i][j]) / L.dq_max[j]);
      least_room = std::min({least_room, trace.q[i][j] - L.q_min[j], L.q_max[j] - trace.q[i][j]});
    }
  std::printf("limits: %zu samples at 1 kHz, peak speed %.0f%% of a joint's limit, least position room %.4f rad\n",
              trace.q.size(), 100 * worst_speed, least_room);
  EXPECT_GT(reachedAt(trace, goal_), 0.0);
  // It did press toward the limits: 0.71 rad of room without the joint goal; with it 0.16-0.21 over seeds
  // and lane widths (float rounding alone moves it by a few centimetres).
  EXPECT_LT(least_room, 0.25);
}

TEST_F(MpcBehaviourTest, GoalSetWithUnreachableGraspsConvergesToTheReachableOne) {
  Pose away = goal_;
  away.translation() += Eigen::Vector3d(2.0, 0, 0);  // 2 m beyond the goal: out of the arm's reach
  Pose in_table = start_;
  in_table.translation().z() = -0.1;  // straight below the start, inside the table
  goals_.tcp_goals = {away, in_table, goal_};
  const Trace trace = driveMock(5.0);
  const double t = reachedAt(trace, goal_);
  std::printf("goal set {2 m away, inside the table, reachable}: reached the reachable one after %.2f s, final error %.4f m\n",
              t, (trace.tcp.back().translation() - goal_.translation()).norm());
  EXPECT_GT(t, 0.0);
  // It stays with the reachable member (the others are 2 m and 0.3 m off). Once there the plan drifts
  // by millimetres (the same with the reachable goal alone): 1.7 mm at 3.5 s, then 0.71 or 1.02 cm at
  // 5 s as float rounding of the weighted mean goes (threads' sums grouped or not).
  EXPECT_TRUE(near(trace.tcp.back(), goal_, 0.02));
}

TEST_F(MpcBehaviourTest, StraightLineCostKeepsTheTcpCloserToTheSegment) {
  auto deviation = [&](const Trace& trace, double* worst) {
    double sum = 0;
    *worst = 0;
    for (const Pose& T : trace.tcp) {
      const double d = distanceToSegment(T.translation(), start_.translation(), goal_.translation());
      sum += d;
      *worst = std::max(*worst, d);
    }
    return sum / static_cast<double>(trace.tcp.size());
  };
  double worst_on = 0, worst_off = 0;
  const Trace on = driveMock(4.0);
  const Trace off = driveMock(4.0, {}, "{straight_line: {enabled: false}}");
  const double mean_on = deviation(on, &worst_on), mean_off = deviation(off, &worst_off);
  std::printf("deviation from the segment start-goal: straight line on mean %.4f m (max %.4f), off mean %.4f m (max %.4f)\n",
              mean_on, worst_on, mean_off, worst_off);
  EXPECT_LT(mean_on, 0.75 * mean_off);  // measured: 0.56
  EXPECT_TRUE(near(on.tcp.back(), goal_));
}

TEST_F(MpcBehaviourTest, TcpStaysOutOfTheCameraViewOfTheHand) {
  // The camera-to-hand capsule crosses the straight path half way, square to it.
  const Eigen::Vector3d mid = 0.5 * (start_.translation() + goal_.translation());
  const Eigen::Vector3d path = (goal_.translation() - start_.translation()).normalized();
  const Eigen::Vector3d across = path.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d camera = mid + 1.2 * across, hand = mid - 0.35 * across;
  const double radius = 0.05;  // the occlusion term's default capsule radius
  auto clearanceOf = [&](const Trace& trace) {
    double least = 1e9;
    for (const Pose& T : trace.tcp) least = std::min(least, distanceToSegment(T.translation(), camera, hand) - radius);
    return least;
  };
  goals_.camera = camera;
  goals_.hand = HandObstacle{hand, 0.05};
  const Trace with = driveMock(5.0);
  const double clear_with = clearanceOf(with);
  // The same run without the occlusion term: the straight path does go through the capsule.
  const double clear_without = clearanceOf(driveMock(5.0, {}, "{occlusion: {enabled: false}}"));
  std::printf("occlusion capsule: least TCP clearance %.3f m with the term, %.3f m without; final error %.4f m\n",
              clear_with, clear_without, (with.tcp.back().translation() - goal_.translation()).norm());
  EXPECT_LT(clear_without, 0.0);
  EXPECT_GT(clear_with, 0.0);
  EXPECT_TRUE(near(with.tcp.back(), goal_, 0.02, 10));
}

TEST_F(MpcBehaviourTest, FollowsATargetMovingAtTenCentimetresPerSecond) {
  // Reach the goal, then the goal moves 0.3 m along y at 0.1 m/s (t = 3 to 6 s) and stops.
  const double t0 = 3.0, t1 = 6.0, speed = 0.1;
  auto target = [&](double t) {
    Pose T = goal_;
    T.translation().y() -= speed * std::clamp(t - t0, 0.0, t1 - t0);
    return T;
  };
  const Trace trace = driveMock(7.5, {}, "{}", [&](double t, MpcGoals& g) { g.tcp_goals = {target(t)}; });
  double lag_sum = 0, lag_max = 0;
  int n = 0;
  for (size_t i = 0; i < trace.tcp.size(); ++i) {
    const double t = static_cast<double>(i) * 0.001;
    if (t < t0 + 1.0 || t > t1) continue;  // steady state: a second after the start, until the stop
    const double lag = (trace.tcp[i].translation() - trace.target[i].translation()).norm();
    lag_sum += lag;
    lag_max = std::max(lag_max, lag);
    ++n;
  }
  const double final_error = (trace.tcp.back().translation() - target(t1).translation()).norm();
  std::printf("moving target 0.1 m/s: steady lag mean %.4f m, max %.4f m; 1.5 s after it stops %.4f m\n", lag_sum / n,
              lag_max, final_error);
  // Measured: mean 0.10 m, max 0.13 m (about a second behind), then 0.018 m 1.5 s after the stop. The MPC
  // knows nothing of the target's motion, and the goal_velocity and stop terms (which make it settle)
  // account for half the lag; the bounds leave room for other seeds and float rounding.
  EXPECT_LT(lag_max, 0.16);
  EXPECT_LT(lag_sum / n, 0.12);
  EXPECT_LT(final_error, 0.03);
}

TEST_F(MpcBehaviourTest, SameSeedSameTrajectoryOtherSeedOtherTrajectoryAnyThreadCount) {
  MppiConfig a, b, other, two_threads;
  a.seed = b.seed = two_threads.seed = 7;
  other.seed = 8;
  two_threads.threads = 2;
  const Trace ta = driveMock(1.5, a), tb = driveMock(1.5, b), tc = driveMock(1.5, other), td = driveMock(1.5, two_threads);
  ASSERT_EQ(ta.q.size(), tb.q.size());
  ASSERT_EQ(ta.q.size(), td.q.size());
  bool same = true, same_threads = true, differs = false;
  for (size_t i = 0; i < ta.q.size(); ++i) {
    same = same && ta.q[i] == tb.q[i];  // bit for bit
    same_threads = same_threads && ta.q[i] == td.q[i];
    differs = differs || ta.q[i] != tc.q[i];
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(same_threads);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace handover
