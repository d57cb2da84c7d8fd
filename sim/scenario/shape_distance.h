#pragma once
// Distances from points to a posed object (its parts) and to the posed human hand (its primitives).
#include <vector>

#include "sim/scenario/hand_model.h"
#include "sim/scenario/object_spec.h"

namespace handover {

// Smallest signed distance from p (world) to any part of the object at T_world_object.
double objectDistance(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p);
// Smallest signed distance from p (world) to the hand primitives posed at T_world_palm.
double handDistance(const std::vector<HandPrimitive>& hand, const Pose& T_world_palm, const Eigen::Vector3d& p);

}  // namespace handover
