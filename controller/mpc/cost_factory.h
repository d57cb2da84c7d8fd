#pragma once
// The explicit list of cost terms the MPC can use, built from the `costs:` section of a config file.
// Each term has a block of its own; a term is on unless its block says `enabled: false`.
#include <memory>
#include <vector>

#include "controller/common/yaml_reader.h"
#include "controller/kinematics/joint_limits.h"
#include "controller/mpc/cost_term.h"

namespace handover {

// Names of every known term, in the order they are evaluated.
const std::vector<std::string>& costTermNames();

// `costs` may be null: every term with its defaults. Unknown terms or keys are errors.
std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const YamlReader* costs, const RolloutKinematics& kin,
                                                     const JointLimits& limits);

}  // namespace handover
