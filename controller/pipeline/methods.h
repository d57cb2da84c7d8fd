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
};

// mpc, mpc-r, mpc-goalset, yang2021, yang2021-r. Throws InputError naming `source` for an unknown name.
const Method& methodByName(const std::string& name, const std::string& source = "--method");
const std::vector<Method>& allMethods();
std::string methodNames();  // "a, b, c"

}  // namespace handover
