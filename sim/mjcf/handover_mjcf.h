#pragma once
// MJCF fragments for a scenario's human side: the object as a free body, the posed hand as a mocap body,
// and the weld that is the human's hold on the object.
#include <string>

#include "sim/scenario/scenario.h"

namespace handover {

// The object at T_world_object: one geom per part, the mass spread by volume. Geoms are named object_<i>.
// A mesh object: its surface as the visual, its convex pieces as the collision geoms object_<i>.
std::string objectMjcf(const ObjectSpec& object, const Pose& T_world_object);

// The hand posed by `grip` at T_world_palm, the weld holding `object` (relative pose fixed by the bodies'
// initial poses, so the hold starts exact) and an exclusion of hand-object contacts: the weld holds the
// object, and finger geoms overlapping it must not push it out of the hand.
std::string humanHandMjcf(const HandModel& hand, const std::string& grip, const Pose& T_world_palm);
std::string gripWeldMjcf();

}  // namespace handover
