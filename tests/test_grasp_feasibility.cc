// The feasibility check: a pose the arm reaches gives a clear configuration at the standoff and on the line
// in, one out of reach has no IK solution, one whose way in is blocked is refused; a shipped scenario is
// feasible and the same scenario with the hand out of the robot's reach is not.
#include <gtest/gtest.h>

#include "controller/collision/obstacles.h"
#include "controller/robot/panda_constants.h"
#include "controller/task/grasp_feasibility.h"
#include "perception/grasp.h"
#include "sim/oracle/scenario_feasibility.h"

namespace handover {
namespace {

const std::string kScenes = HANDOVER_TEST_SCENES_DIR;

class Feasibility : public ::testing::Test {
 protected:
  Feasibility()
      : chain_(KinematicChain::fromUrdfFile(kScenes + "/panda/panda.urdf")),
        collision_(CollisionModel::fromYamlFile(kScenes + "/panda/collision_spheres.yaml", chain_)) {
    table_.centre = Eigen::Vector3d(0.35, 0, -0.025);  // scenes/world/world.xml
    table_.half_extents = Eigen::Vector3d(0.5, 0.6, 0.025);
  }
  double tableDistance(const Eigen::Vector3d& p) const { return signedDistance(table_, p); }
  // A grasp the arm takes from above, its standoff straight over it.
  Pose graspFromAbove() const {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // z down
    T.translation() = Eigen::Vector3d(0.5, 0.1, 0.2);
    return T;
  }
  KinematicChain chain_;
  CollisionModel collision_;
  BoxObstacle table_;
};

TEST_F(Feasibility, AReachableGraspGivesClearConfigurationsAtItsStandoffAndAtTheGrasp) {
  const FeasibilityConfig config;
  const GraspFeasibility f(chain_, collision_, config);
  const Pose G = graspFromAbove();
  const auto env = [&](const Eigen::Vector3d& p) { return tableDistance(p); };
  const GraspReach r = f.check(G, 0.15, env, pandaHome());
  ASSERT_TRUE(r.feasible) << r.blocked;
  EXPECT_LT((chain_.tipPose(r.q_grasp).translation() - G.translation()).norm(), config.position_tolerance);
  EXPECT_LT((chain_.tipPose(r.q_standoff).translation() - standoffPose(G, 0.15).translation()).norm(), config.position_tolerance);
  const JointLimits& L = chain_.limits();
  for (const Vec7& q : {r.q_grasp, r.q_standoff}) {
    EXPECT_TRUE((q.array() >= L.q_min.array() + 0.009).all() && (q.array() <= L.q_max.array() - 0.009).all());
    EXPECT_EQ(f.collision(q, env), "");
  }
}

TEST_F(Feasibility, AGraspOutOfReachHasNoIkSolution) {
  const GraspFeasibility f(chain_, collision_);
  Pose G = graspFromAbove();
  G.translation() = Eigen::Vector3d(1.4, 0, 0.3);
  const GraspReach r = f.check(G, 0.15, [&](const Eigen::Vector3d& p) { return tableDistance(p); }, pandaHome());
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.ik_solutions, 0);
  EXPECT_EQ(r.blocked, "no IK solution");
}

TEST_F(Feasibility, AnObstacleOnTheWayInMakesTheGraspInfeasible) {
  const GraspFeasibility f(chain_, collision_);
  const Pose G = graspFromAbove();
  // A ball just above the grasp: the standoff configurations are clear of it, the line in is not.
  const Eigen::Vector3d ball = G.translation() + Eigen::Vector3d(0, 0, 0.02);
  const auto env = [&](const Eigen::Vector3d& p) { return std::min(tableDistance(p), (p - ball).norm() - 0.03); };
  const GraspReach r = f.check(G, 0.15, env, pandaHome());
  EXPECT_FALSE(r.feasible);
  EXPECT_GT(r.ik_solutions, 0);
  EXPECT_NE(r.blocked.find("hits the surroundings"), std::string::npos) << r.blocked;
}

TEST_F(Feasibility, AShippedScenarioIsFeasibleAndOutOfReachItIsNot) {
  Scenario s = loadScenario(kScenes + "/scenarios/location_pepper_bottle_center_cap.yaml", kScenes);
  const GraspFeasibility f(chain_, collision_);
  const ScenarioFeasibility ok = checkScenarioFeasibility(s, OracleGraspConfig{}, f, 0.15, table_);
  ASSERT_TRUE(ok.feasible) << ok.reason;
  EXPECT_GT(ok.grasps, 10);
  EXPECT_LT((chain_.tipPose(ok.reach.q_grasp).translation() - ok.T_base_grasp.translation()).norm(),
            FeasibilityConfig{}.position_tolerance);
  s.hand_position.x() = 1.45;  // the palm 1.45 m out: no grasp on the object is in the arm's reach
  const ScenarioFeasibility far = checkScenarioFeasibility(s, OracleGraspConfig{}, f, 0.15, table_);
  EXPECT_FALSE(far.feasible);
  EXPECT_EQ(far.checked, 2 * far.grasps);
  EXPECT_EQ(far.reason, "no IK solution");
}

}  // namespace
}  // namespace handover
