#pragma once
// Whether a scenario's handover can be done at all: the oracle's grasps on the object at the handover
// pose (no noise; clear of the hand and the table, not from behind), each in both flips, checked with
// GraspFeasibility against the table and the human hand's true primitives. The object itself is not an
// obstacle for the arm (the grasp's own check keeps the open gripper clear of it). A configuration whose
// every grasp fails is infeasible: no method can succeed there, so its failures are not a method's.
#include <string>
#include <vector>

#include "controller/collision/obstacles.h"
#include "controller/task/grasp_feasibility.h"
#include "sim/oracle/oracle_perception.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct ScenarioFeasibility {
  bool feasible = false;
  int grasps = 0;    // oracle grasps at the handover pose
  int checked = 0;   // grasp poses checked (two flips each) until the first feasible one
  int grasp_id = -1; // the first feasible grasp, its flip and configurations
  bool flipped = false;
  Pose T_base_grasp = Pose::Identity();
  GraspReach reach;
  std::string reason;  // when infeasible: no grasps, or what blocked the last grasp checked
};

// The grasps the oracle offers at the scenario's handover pose (no noise), base frame, best scored first:
// clear of the hand and the table, not from behind; each once (unflipped), with its index among the
// sampled grasps.
struct OfferedGrasp {
  int id;
  Pose T_base_tcp;
};
std::vector<OfferedGrasp> offeredGrasps(const Scenario& scenario, const OracleGraspConfig& oracle);

ScenarioFeasibility checkScenarioFeasibility(const Scenario& scenario, const OracleGraspConfig& oracle,
                                             const GraspFeasibility& feasibility, double standoff_m,
                                             const BoxObstacle& table);

}  // namespace handover
