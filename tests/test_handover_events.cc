// The human side in physics: HandoverSim's release rule with a scripted gripper, drop and robot-human
// contact detection, and the 45 degree rotation once the robot starts moving.
#include <cmath>

#include "controller/kinematics/inverse_kinematics.h"
#include "tests/human_test_fixtures.h"

namespace handover {
namespace {

using testing_support::HandoverRig;
using testing_support::scenario;

constexpr double kPi = 3.14159265358979323846;

// The cracker box standing on the human's palm at (0.55, 0, 0.25), already at the handover pose.
const char* kBoxOnPalm = "object: cracker_box\nholding: bottom\nhand_position: [0.55, 0.0, 0.25]\ntremor_m: 0\n"
                         "approach: {duration_s: 0}\n";
constexpr double kBoxTop = 0.25 + 0.002 + 0.21;

// TCP pointing down at (x, y, z), the fingers closing along the base x axis (across the box's 60 mm).
Pose topDownGrasp(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.linear().col(0) = Eigen::Vector3d::UnitY();
  T.linear().col(1) = Eigen::Vector3d::UnitX();
  T.linear().col(2) = -Eigen::Vector3d::UnitZ();
  T.translation() = p;
  return T;
}

Vec7 ikOrDie(const KinematicChain& chain, const Pose& T) {
  const IkResult r = solveIk(chain, T, pandaHome());
  EXPECT_TRUE(r.converged) << r.position_error << " m, " << r.angle_error << " rad";
  return r.q;
}

SimRobotConfig robotAt(const Vec7& q) {
  SimRobotConfig c;
  c.q_initial = q;
  return c;
}

// Joint velocities moving the TCP at linear velocity v with a fixed orientation.
Vec7 cartesianVelocity(const KinematicChain& chain, const Vec7& q, const Eigen::Vector3d& v) {
  Pose T;
  Mat6x7 J;
  chain.tipPoseJacobian(q, T, J);
  Vec6 twist = Vec6::Zero();
  twist.head<3>() = v;
  return J.transpose() * (J * J.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(twist);
}

TEST(ReleaseRule, HumanLetsGoAfterBothFingersHeldTheObjectFor100ms) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(testing_support::kScenes + "/panda/panda.urdf");
  const Vec7 q = ikOrDie(chain, topDownGrasp({0.55, 0.0, kBoxTop - 0.03}));
  HandoverRig rig(scenario(kBoxOnPalm), robotAt(q));
  HandoverMonitor& monitor = rig.handover->monitor();
  rig.run(0.3);
  EXPECT_TRUE(rig.handover->human().holding()) << "the open gripper around the box is no reason to let go";
  EXPECT_FALSE(monitor.robotTouchesObject());
  ASSERT_TRUE(rig.robot->grasp(0.06, 0.1, 40));
  // The pads may bounce off the box once on impact: the rule counts the last uninterrupted hold.
  double first_both = -1, both_since = -1, previous = 0;
  int holds = 0;
  for (int i = 0; i < 1500 && rig.handover->human().holding(); ++i) {
    rig.step();
    const double both = monitor.bothFingersDuration();
    if (both > 0 && previous == 0) {
      both_since = rig.world().time() - rig.world().timestep();
      if (first_both < 0) first_both = both_since;
      ++holds;
    }
    previous = both;
  }
  ASSERT_GT(first_both, 0.3) << "the fingers never closed on the box";
  const HandoverEvent* released = monitor.first(HandoverEventType::kHumanReleased);
  ASSERT_NE(released, nullptr);
  EXPECT_NEAR(released->time - both_since, 0.1, 0.0025);
  EXPECT_LE(holds, 2) << "the pads chatter on the box";
  EXPECT_LT(released->time - first_both, 0.2);
  const double z_at_release = rig.handover->objectPose().translation().z();
  rig.run(2.0);
  EXPECT_TRUE(monitor.heldByRobot());
  EXPECT_FALSE(monitor.dropped());
  EXPECT_TRUE(rig.robot->readOnce().is_grasped);
  EXPECT_LT(std::abs(rig.handover->objectPose().translation().z() - z_at_release), 0.005);
  EXPECT_TRUE(monitor.contacts().empty()) << "the gripper touched the human";
  std::printf("both fingers from %.3f s (%d holds, the last from %.3f s), released at %.3f s; box moved %.2f mm "
              "after release\n", first_both, holds, both_since, released->time, 1000 * std::abs(rig.handover->objectPose().translation().z() - z_at_release));
}

// With push on, the first robot-object contact starts the human pushing the object into the gripper,
// along the gripper's approach axis (here straight up).
TEST(Push, StartsAtFirstRobotContactAndGoesIntoTheGripper) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(testing_support::kScenes + "/panda/panda.urdf");
  const Vec7 q = ikOrDie(chain, topDownGrasp({0.55, 0.0, kBoxTop - 0.03}));
  HandoverRig rig(scenario(std::string(kBoxOnPalm) + "push: {distance_m: 0.02, duration_s: 0.3}\n"), robotAt(q));
  ASSERT_TRUE(rig.robot->grasp(0.06, 0.1, 40));
  double first_contact = -1;
  for (int i = 0; i < 1000 && first_contact < 0; ++i) {
    rig.step();
    if (rig.handover->monitor().robotTouchesObject()) first_contact = rig.world().time();
  }
  ASSERT_GT(first_contact, 0);
  rig.step();
  const HumanMotion& motion = rig.handover->human().motion();
  EXPECT_TRUE(motion.pushStarted());
  const Eigen::Vector3d palm_then = motion.T_world_palm(first_contact).translation();
  const Eigen::Vector3d palm_pushed = motion.T_world_palm(first_contact + 0.4).translation();
  EXPECT_NEAR((palm_pushed - palm_then).z(), 0.02, 1e-6);
  EXPECT_NEAR((palm_pushed - palm_then).head<2>().norm(), 0, 1e-6);
}

TEST(DropDetection, ObjectLetGoWithNoRobotIsADrop) {
  HandoverRig rig(scenario(kBoxOnPalm));
  rig.run(0.2);
  rig.handover->human().letGo();
  rig.run(1.5);
  const HandoverMonitor& monitor = rig.handover->monitor();
  const HandoverEvent* released = monitor.first(HandoverEventType::kHumanReleased);
  const HandoverEvent* dropped = monitor.first(HandoverEventType::kObjectDropped);
  ASSERT_NE(released, nullptr);
  ASSERT_NE(dropped, nullptr);
  EXPECT_LT(dropped->time - released->time, 1.0);
  EXPECT_FALSE(monitor.heldByRobot());
  EXPECT_LT(rig.handover->objectPose().translation().z(), 0.2) << "it fell";
  std::printf("released %.3f s, dropped %.3f s (%s)\n", released->time, dropped->time, dropped->detail.c_str());
}

TEST(ContactDetection, RobotTouchingTheHumansForearmIsRecorded) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(testing_support::kScenes + "/panda/panda.urdf");
  // Above the forearm, which runs from the palm (x 0.55) toward the human (+x) at z about 0.24.
  Vec7 q = ikOrDie(chain, topDownGrasp({0.72, 0.0, 0.40}));
  HandoverRig rig(scenario(kBoxOnPalm), robotAt(q));
  const HandoverMonitor& monitor = rig.handover->monitor();
  // Down at up to 0.1 m/s, smoothly, until touching; then a smooth stop.
  double speed = 0, stop_at = -1;
  rig.step();
  for (int i = 0; i < 4000; ++i) {
    const double t = rig.world().time();
    if (stop_at < 0 && monitor.robotTouchesHuman()) stop_at = t;
    speed = stop_at < 0 ? 0.1 * std::min(1.0, (1 - std::cos(kPi * std::min(t / 0.5, 1.0))) / 2)
                        : 0.1 * std::max(0.0, (1 + std::cos(kPi * std::min((t - stop_at) / 0.2, 1.0))) / 2);
    JointVelocities cmd;
    cmd.dq = cartesianVelocity(chain, rig.state.q_d, {0, 0, -speed});
    rig.step(cmd);
    if (stop_at >= 0 && t > stop_at + 0.3) break;
  }
  ASSERT_GE(stop_at, 0) << "never touched";
  ASSERT_EQ(monitor.contacts().size(), 1u);
  const ContactEpisode& c = monitor.contacts().front();
  const HandoverEvent* e = monitor.first(HandoverEventType::kRobotHumanContact);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->time, c.start, 1e-12);
  EXPECT_TRUE(c.human_geoms.count("human_forearm")) << *c.human_geoms.begin();
  EXPECT_TRUE(c.robot_bodies.count("panda_leftfinger") || c.robot_bodies.count("panda_rightfinger") ||
              c.robot_bodies.count("panda_hand"));
  EXPECT_GT(c.peak_force_n, 1.0);
  EXPECT_TRUE(rig.handover->human().holding());
  std::printf("contact at %.3f s: %s on %s, peak %.1f N\n", c.start, e->detail.c_str(), c.human_geoms.begin()->c_str(),
              c.peak_force_n);
}

TEST(Rotation, ObjectTurns45DegreesAboutItsStandingAxisOnceTheRobotMoves) {
  HandoverRig rig(scenario("object: pepper_bottle\nholding: base\nlocation: center\ntremor_m: 0\n"
                           "approach: {duration_s: 0}\nrotate_deg: 45\nrotate_duration_s: 1.0\n"));
  rig.run(0.5);
  const HumanMotion& motion = rig.handover->human().motion();
  EXPECT_FALSE(motion.rotationStarted()) << "the robot has not moved";
  const Pose before = rig.handover->objectPose();
  // Joint 1 swings away from the human and back: a smooth velocity bump.
  for (int i = 0; i < 2500; ++i) {
    const double t = i * 1e-3;
    JointVelocities cmd;
    cmd.dq[0] = t < 1.0 ? -0.2 * (1 - std::cos(2 * kPi * t)) / 2 : 0.0;
    rig.step(cmd);
  }
  ASSERT_TRUE(motion.rotationStarted());
  EXPECT_GT(motion.rotationStart(), 0.5);
  EXPECT_LT(motion.rotationStart(), 0.8);
  const Pose after = rig.handover->objectPose();
  const Eigen::AngleAxisd turn(after.linear() * before.linear().transpose());
  EXPECT_NEAR(turn.angle() * 180 / kPi, 45.0, 1.0);
  EXPECT_GT(std::abs(turn.axis().dot(before.linear().col(2))), 0.999);
  EXPECT_LT((after.translation() - before.translation()).norm(), 0.005);
  EXPECT_TRUE(rig.handover->human().holding());
  std::printf("rotation started %.3f s; turned %.2f deg about the standing axis\n", motion.rotationStart(),
              turn.angle() * 180 / kPi);
}

}  // namespace
}  // namespace handover
