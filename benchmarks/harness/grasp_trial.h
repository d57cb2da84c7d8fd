#pragma once
// A grasp executed in simulation, to measure grasp quality: the Panda's hand alone (a mocap body) comes
// in along the grasp's approach from its standoff to the grasp pose while the scripted human holds the
// object at its handover pose, closes with the Grasp state's force, waits for the human to let go, lifts
// the object and shakes it. The grasp holds if the object is still in the hand at the end.
#include <string>

#include "perception/grasp.h"
#include "sim/scenario/scenario.h"

namespace handover {

struct GraspTrialConfig {
  double standoff_m = 0.15;     // start this far back along the approach
  double approach_speed = 0.12; // m/s, as the Grasp state's straight line
  double close_speed = 0.1, close_force = 40;  // m/s, N
  double hold_s = 0.4;          // after closing: the human lets go 0.1 s after both fingers touch
  double lift_m = 0.15, lift_s = 0.6;
  double shake_m = 0.03, shake_deg = 15, shake_hz = 2, shake_s = 1.0;
};

struct GraspTrialResult {
  bool held = false;
  bool released = false;       // the human let go (both fingers touched the object)
  bool hand_contact = false;   // the gripper touched the human on the way
  double width = 0;            // finger width at the end, m
};

// Runs the scenario to its handover pose, then the trial. Deterministic.
GraspTrialResult runGraspTrial(const Scenario& scenario, const Pose& T_base_grasp, const GraspTrialConfig& config = {});

}  // namespace handover
