#include "controller/pipeline/methods.h"

#include "controller/common/input_error.h"

namespace handover {

const std::vector<Method>& allMethods() {
  static const std::vector<Method> methods{
      {"mpc", true, false, false},
      {"mpc-r", true, true, false},
      {"mpc-goalset", true, false, true},
      {"yang2021", false, false, false},
      {"yang2021-r", false, true, false},
      // RMPflow, not yet measured on every suite: only with --methods.
      {"rmpflow", false, false, false, true, false},
      {"rmpflow-r", false, true, false, true, false},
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
