#pragma once
// Obstacles for the MPC read from the simulated world itself, so they cannot drift from the scene files.
#include <string>

#include "controller/collision/obstacles.h"
#include "sim/mujoco/world.h"

namespace handover {

// An axis-aligned box geom (e.g. "table_top") as a box obstacle in the base (world) frame.
// Throws InputError for an unknown geom, one that is not a box, or one that is rotated.
BoxObstacle boxObstacleFromGeom(const World& world, const std::string& geom_name);

}  // namespace handover
