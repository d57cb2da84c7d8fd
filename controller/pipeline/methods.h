#pragma once
// The compared methods, by the names the paper's figures use.
#include <string>
#include <vector>

namespace handover {

// How a method moves the arm: the MPC (mpc_policy.h), RMPflow (rmpflow_policy.h: the baseline as Yang et
// al. 2021 built it), or a task-space attractor with resolved-rate IK (reactive_policy.h).
enum class Motion { mpc, rmpflow, attractor };
const char* motionName(Motion m);  // "mpc", "rmpflow", "attractor"

struct Method {
  std::string name;
  Motion motion = Motion::mpc;
  bool reachability = false;  // the -R variants: grasp selection with the reachability model
  bool goal_set = false;      // MPC toward the set of grasps' standoffs
  bool in_suites = true;      // run by a suite when no --methods are given
};

// mpc, mpc-r, mpc-goalset, yang2021, yang2021-r (the suites' default), attractor, attractor-r. Throws
// InputError naming `source` for an unknown name.
const Method& methodByName(const std::string& name, const std::string& source = "--method");
const std::vector<Method>& allMethods();
std::string methodNames();  // "a, b, c"

}  // namespace handover
