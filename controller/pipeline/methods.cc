#include "controller/pipeline/methods.h"

#include "controller/common/input_error.h"

namespace handover {

const char* motionName(Motion m) {
  switch (m) {
    case Motion::mpc: return "mpc";
    case Motion::rmpflow: return "rmpflow";
    case Motion::attractor: return "attractor";
  }
  return "";
}

const std::vector<Method>& allMethods() {
  static const std::vector<Method> methods{
      {"mpc", Motion::mpc, false, false},
      {"mpc-r", Motion::mpc, true, false},
      {"mpc-goalset", Motion::mpc, false, true},
      {"yang2021", Motion::rmpflow, false, false},
      {"yang2021-r", Motion::rmpflow, true, false},
      // The simpler baseline this project began with, for comparison: only with --methods.
      {"attractor", Motion::attractor, false, false, false},
      {"attractor-r", Motion::attractor, true, false, false},
  };
  return methods;
}

std::string methodNames() {
  std::string out;
  for (const Method& m : allMethods()) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

const Method& methodByName(const std::string& name, const std::string& source) {
  for (const Method& m : allMethods())
    if (m.name == name) return m;
  throw InputError(source, name, "unknown method (known: " + methodNames() + ")");
}

}  // namespace handover
