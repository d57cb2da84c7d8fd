#include "sim/oracle/scenario_feasibility.h"

#include <algorithm>

#include "controller/robot/panda_constants.h"
#include "perception/grasp.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/oracle/open_gripper_clearance.h"

namespace handover {

ScenarioFeasibility checkScenarioFeasibility(const Scenario& s, const OracleGraspConfig& oracle,
                                             const GraspFeasibility& feasibility, double standoff_m,
                                             const BoxObstacle& table) {
  ScenarioFeasibility out;
  const GripperGeometry gripper;
  const std::vector<ObjectGrasp> grasps = sampleAntipodalGrasps(s.object, gripper, oracle.sampling);
  const std::vector<HandPrimitive> primitives = s.hand.posed(s.holdingWay().grip);
  const PosedHand hand(primitives);
  const OpenGripperClearance clearance(oracle.limits(), gripper);
  const Pose T_palm = s.T_world_palm(), T_object = s.T_world_object();
  const Pose T_palm_base = T_palm.inverse();
  const EnvironmentDistance environment = [&](const Eigen::Vector3d& p) {
    return std::min(signedDistance(table, p), handDistance(primitives, T_palm, p));
  };
  // The grasps the oracle would offer here, best scored first, as a selector would try them.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(grasps.size()); ++i)
    if (clearance.accepts(T_object * grasps[i].T_object_tcp, T_palm_base, hand)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return grasps[a].score > grasps[b].score; });
  out.grasps = static_cast<int>(order.size());
  out.reason = order.empty() ? "no grasp clear of the hand and the table" : "";
  for (int i : order) {
    const Pose T = T_object * grasps[i].T_object_tcp;
    for (bool flip : {false, true}) {
      const Pose G = flip ? flippedGrasp(T) : T;
      ++out.checked;
      GraspReach reach = feasibility.check(G, standoff_m, environment, pandaHome());
      if (reach.feasible) {
        out.feasible = true;
        out.grasp_id = i;
        out.flipped = flip;
        out.T_base_grasp = G;
        out.reach = reach;
        out.reason.clear();
        return out;
      }
      out.reason = reach.blocked;
    }
  }
  return out;
}

}  // namespace handover
