#pragma once
// The human's script against the table and the robot standing at home: the handover pose, then the
// approach sampled every 10 ms from rest to it, then the rest pose. Everywhere the hand and the object stay
// 1 cm above the table top (as checked at load for the handover pose) and clear of the robot's collision
// spheres (base frame centre and radius; `links` names each sphere's link). Throws InputError (the
// scenario's file; key location or hand_position for the handover pose, rest_position at rest, approach
// between them with the time; what would go into what).
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace handover {

void checkApproachClear(const Scenario& scenario, const std::vector<Eigen::Vector4d>& robot_spheres,
                        const std::vector<std::string>& links);

}  // namespace handover
