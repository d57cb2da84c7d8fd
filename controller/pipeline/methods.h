#pragma once
// The compared methods, by the names the paper's figures use.
#include <string>
#include <vector>

namespace handover {

struct Method {
  std::string name;
  bool mpc = false;           // MPC motion (else the reactive baseline of Yang et al. 2021)
  bool reachability = false;  // the -R variants: grasp selection with the reachability model
  bool goal_set = false;      // MPC toward the set of grasps' standoffs
  bool rmpflow = false;       // RMPflow motion (rmpflow_policy.h), the baseline as Yang et al. 2021 built it
  bool in_suites = true;      // run by a suite when no --methods are given
};

// mpc, mpc-r, mpc-goalset, yang2021, yang2021-r (the suites' default), rmpflow, rmpflow-r. Throws InputError
// naming `source` for an unknown name.
const Method& methodByName(const std::string& name, const std::string& source = "--method");
const std::vector<Method>& allMethods();
std::string methodNames();  // "a, b, c"

}  // namespace handover
