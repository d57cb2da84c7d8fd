#include "sim/oracle/scenario_feasibility.h"

#include <algorithm>
#include <numeric>

#include "controller/geometry/primitive_distance.h"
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
  Pose T_table = Pose::Identity();
  T_table.translation() = table.centre;
  const EnvironmentDistance environment = [&](const Eigen::Vector3d& p) {
    return std::min(geometry::boxDistance(T_table, table.half_extents, p), handDistance(primitives, T_palm, p));
  };
  // Best scored first, as a selector would try them.
  std::vector<int> order(grasps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return grasps[a].score > grasps[b].score; });
  for (int i : order) {
    const Pose T = T_object * grasps[i].T_object_tcp;
    if (!clearance.accepts(T, T_palm_base, hand)) continue;
    ++out.grasps;
  }
  out.reason = out.grasps == 0 ? "no grasp clear of the hand and the table" : "";
  for (int i : order) {
    const Pose T = T_object * grasps[i].T_object_tcp;
    if (!clearance.accepts(T, T_palm_base, hand)) continue;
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
