#include "sim/oracle/scenario_feasibility.h"

#include <algorithm>

#include "controller/robot/panda_constants.h"
#include "perception/grasp.h"
#include "sim/oracle/antipodal_grasps.h"
#include "sim/oracle/open_gripper_clearance.h"

namespace handover {

std::vector<OfferedGrasp> offeredGrasps(const Scenario& s, const OracleGraspConfig& oracle) {
  const GripperGeometry gripper;
  const std::vector<ObjectGrasp> grasps = sampleAntipodalGrasps(s.object, gripper, oracle.sampling);
  const PosedHand hand(s.hand.posed(s.holdingWay().grip));
  const OpenGripperClearance clearance(oracle.limits(), gripper);
  const Pose T_object = s.T_world_object(), T_palm_base = s.T_world_palm().inverse();
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(grasps.size()); ++i)
    if (clearance.accepts(T_object * grasps[i].T_object_tcp, T_palm_base, hand, grasps[i].width)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return grasps[a].score > grasps[b].score; });
  std::vector<OfferedGrasp> offered;
  for (int i : order) offered.push_back({i, T_object * grasps[i].T_object_tcp});
  return offered;
}

ScenarioFeasibility checkScenarioFeasibility(const Scenario& s, const OracleGraspConfig& oracle,
                                             const GraspFeasibility& feasibility, double standoff_m,
                                             const BoxObstacle& table) {
  ScenarioFeasibility out;
  const std::vector<HandPrimitive> primitives = s.hand.posed(s.holdingWay().grip);
  const Pose T_palm = s.T_world_palm();
  const EnvironmentDistance environment = [&](const Eigen::Vector3d& p) {
    return std::min(signedDistance(table, p), handDistance(primitives, T_palm, p));
  };
  // The grasps the oracle would offer here, best scored first, as a selector would try them.
  const std::vector<OfferedGrasp> grasps = offeredGrasps(s, oracle);
  out.grasps = static_cast<int>(grasps.size());
  out.reason = grasps.empty() ? "no grasp clear of the hand and the table" : "";
  for (const OfferedGrasp& g : grasps) {
    for (bool flip : {false, true}) {
      const Pose G = flip ? flippedGrasp(g.T_base_tcp) : g.T_base_tcp;
      ++out.checked;
      GraspReach reach = feasibility.check(G, standoff_m, environment, pandaHome());
      if (reach.feasible) {
        out.feasible = true;
        out.grasp_id = g.id;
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
