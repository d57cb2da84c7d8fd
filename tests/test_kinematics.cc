// Kinematics from the URDF: FK against MuJoCo's own body poses, Jacobian against finite differences,
// the joint-limit table against Franka's figures, and clear errors for bad URDFs.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "controller/common/input_error.h"
#include "controller/kinematics/inverse_kinematics.h"
#include "controller/kinematics/kinematic_chain.h"
#include "controller/robot/panda_constants.h"
#include "sim/mjcf/scene_builder.h"
#include "sim/mujoco/world.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;
const std::string kUrdf = kScenes + "/panda/panda.urdf";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

Vec7 randomQ(const KinematicChain& chain, std::mt19937& rng) {
  Vec7 q;
  for (int i = 0; i < kDof; ++i)
    q[i] = std::uniform_real_distribution<double>(chain.limits().q_min[i], chain.limits().q_max[i])(rng);
  return q;
}

// Largest position and rotation (Frobenius) difference between chain frames and MuJoCo bodies.
std::pair<double, double> maxFrameError(const KinematicChain& chain, World& world, int configurations,
                                        const std::vector<std::string>& frames) {
  std::mt19937 rng(42);
  const mjModel* m = world.model();
  mjData* d = world.data();
  double max_p = 0, max_r = 0;
  std::vector<Pose> T;
  for (int n = 0; n < configurations; ++n) {
    const Vec7 q = randomQ(chain, rng);
    for (int i = 0; i < kDof; ++i) d->qpos[m->jnt_qposadr[world.id(mjOBJ_JOINT, chain.jointNames()[i])]] = q[i];
    mj_kinematics(m, d);
    chain.forward(q, T);
    for (const std::string& name : frames) {
      const int b = world.id(mjOBJ_BODY, name);
      const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      const Pose& Tc = T[chain.frameIndex(name)];
      max_p = std::max(max_p, (Tc.translation() - p).norm());
      max_r = std::max(max_r, (Tc.linear() - R).norm());
    }
  }
  return {max_p, max_r};
}

TEST(Kinematics, ChainHasEveryLinkFromBaseToTcp) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  ASSERT_EQ(chain.numFrames(), 11);
  EXPECT_EQ(chain.frameName(0), "panda_link0");
  EXPECT_EQ(chain.frameName(8), "panda_link8");
  EXPECT_EQ(chain.frameName(9), "panda_hand");
  EXPECT_EQ(chain.frameName(10), "panda_hand_tcp");
  EXPECT_EQ(chain.jointNames()[6], "panda_joint7");
}

TEST(Kinematics, FkMatchesMujocoBodiesOfTheSceneOn200Configurations) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  SceneConfig config;
  config.scenes_dir = kScenes;
  auto world = World::fromXml(buildSceneMjcf(config), "scene");
  std::vector<std::string> frames;
  for (int i = 0; i < chain.numFrames(); ++i) frames.push_back(chain.frameName(i));
  const auto [p, r] = maxFrameError(chain, *world, 200, frames);
  EXPECT_LT(p, 1e-9);
  EXPECT_LT(r, 1e-9);
}

TEST(Kinematics, FkMatchesMujocosOwnUrdfImport) {
  // MuJoCo's URDF parser is independent of ours: load the same file with it (keeping static links).
  std::string urdf = readFile(kUrdf);
  urdf = replaced(urdf, "<robot name=\"panda\">",
                  "<robot name=\"panda\"><mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" "
                            "autolimits=\"true\"/></mujoco>");
  auto world = World::fromXml(urdf, "panda.urdf via MuJoCo");
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  const auto [p, r] = maxFrameError(chain, *world, 200, {"panda_link1", "panda_link4", "panda_link7", "panda_link8",
                                                         "panda_hand", "panda_hand_tcp"});
  EXPECT_LT(p, 1e-9);
  EXPECT_LT(r, 1e-9);
}

TEST(Kinematics, HomeTcpMatchesFrankasPublishedPose) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  const Pose T = chain.tipPose(pandaHome());
  // Franka's home: flange at (0.3069, 0, 0.5903); TCP 0.1034 m below it, pointing down.
  EXPECT_NEAR(T.translation().x(), 0.3069, 1e-3);
  EXPECT_NEAR(T.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(T.translation().z(), 0.5903 - 0.1034, 1e-3);
  EXPECT_NEAR(T.linear().col(2).z(), -1.0, 1e-9);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  std::mt19937 rng(3);
  const double h = 1e-6;
  double max_err = 0;
  for (int n = 0; n < 50; ++n) {
    const Vec7 q = randomQ(chain, rng);
    Pose T;
    Mat6x7 J;
    chain.tipPoseJacobian(q, T, J);
    for (int j = 0; j < kDof; ++j) {
      Vec7 qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Pose Tp = chain.tipPose(qp), Tm = chain.tipPose(qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
      max_err = std::max(max_err, (J.block<3, 1>(0, j) - v).cwiseAbs().maxCoeff());
      max_err = std::max(max_err, (J.block<3, 1>(3, j) - w).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(max_err, 1e-6);
}

// IK from home reaches the TCP pose of random configurations (so reachable by construction) inside
// the joint limits; a pose 2 m away is reported as not converged.
TEST(InverseKinematics, ReachesRandomReachablePosesFromHome) {
  const KinematicChain chain = KinematicChain::fromUrdfFile(kUrdf);
  const JointLimits& L = chain.limits();
  std::mt19937 rng(5);
  int converged = 0, trials = 100;
  for (int i = 0; i < trials; ++i) {
    Vec7 q;
    for (int j = 0; j < kDof; ++j)
      q[j] = std::uniform_real_distribution<double>(0.3 * L.q_min[j] + 0.7 * pandaHome()[j], 0.3 * L.q_max[j] + 0.7 * pandaHome()[j])(rng);
    const Pose target = chain.tipPose(q);
    const IkResult r = solveIk(chain, target, pandaHome());
    if (!r.converged) continue;
    ++converged;
    const Pose reached = chain.tipPose(r.q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-4);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 1e-3);
    EXPECT_TRUE((r.q.array() >= L.q_min.array()).all() && (r.q.array() <= L.q_max.array()).all());
  }
  EXPECT_GE(converged, 95) << "of " << trials;
  Pose far = chain.tipPose(pandaHome());
  far.translation() += Eigen::Vector3d(2, 0, 0);
  const IkResult r = solveIk(chain, far, pandaHome());
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.position_error, 1.0);
}

TEST(Kinematics, JointLimitTableIsFrankas) {
  const JointLimits L = KinematicChain::fromUrdfFile(kUrdf).limits();
  const Vec7 q_max = (Vec7() << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished();
  const Vec7 q_min = (Vec7() << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973).finished();
  const Vec7 dq = (Vec7() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
  const Vec7 ddq = (Vec7() << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  const Vec7 jerk = (Vec7() << 7500, 3750, 5000, 6250, 7500, 10000, 10000).finished();
  const Vec7 tau = (Vec7() << 87, 87, 87, 87, 12, 12, 12).finished();
  EXPECT_TRUE(L.q_max.isApprox(q_max));
  EXPECT_TRUE(L.q_min.isApprox(q_min));
  EXPECT_TRUE(L.dq_max.isApprox(dq));
  EXPECT_TRUE(L.ddq_max.isApprox(ddq));
  EXPECT_TRUE(L.dddq_max.isApprox(jerk));
  EXPECT_TRUE(L.tau_max.isApprox(tau));
}

// The error message must name the file and the problem.
void expectUrdfError(const std::string& xml, const std::string& must_contain, const std::string& tip = "panda_hand_tcp") {
  try {
    KinematicChain::fromUrdf(parseUrdf(xml, "broken.urdf"), "panda_link0", tip);
    FAIL() << "no error for a URDF that should fail with '" << must_contain << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos) << e.what();
  }
}

TEST(Kinematics, MissingUrdfNamesTheFile) {
  try {
    KinematicChain::fromUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(Kinematics, MalformedUrdfsGiveClearErrors) {
  const std::string good = readFile(kUrdf);
  expectUrdfError(good.substr(0, good.size() / 2), "malformed XML");
  expectUrdfError("<robt name='x'/>", "no <robot> root");
  expectUrdfError(replaced(good, "<motion_limits acceleration=\"10\" jerk=\"5000\"/>", ""),
                  "joint 'panda_joint3': missing <motion_limits");
  expectUrdfError(good, "has 5 revolute joints, expected 7", "panda_link5");
  expectUrdfError(good, "link 'no_such_link': no such link", "no_such_link");
  expectUrdfError(replaced(good, "<joint name=\"panda_joint2\" type=\"revolute\">",
                                     "<joint name=\"panda_joint2\" type=\"prismatic\">"),
                  "joint 'panda_joint2': only revolute and fixed joints");
}

}  // namespace
}  // namespace handover
