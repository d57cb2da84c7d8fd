#pragma once
// The scripted approach, checked along its whole path: sampled every 10 ms from rest to the handover pose,
// the hand and the object stay 1 cm above the table top (as at the handover pose) and clear of the robot
// standing at home (its collision spheres, base frame centre and radius; `links` names each sphere's link).
// Throws InputError (the scenario's file; key rest_position while the hand is still at rest, else
// approach; the time and what would touch what).
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace handover {

void checkApproachClear(const Scenario& scenario, const std::vector<Eigen::Vector4d>& robot_spheres,
                        const std::vector<std::string>& links);

}  // namespace handover
