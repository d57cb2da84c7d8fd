#pragma once
// Converts a URDF (as urdfdom reads it) into MJCF bodies, so that the simulated robot is built from the
// very file the controller's kinematics reads.
//
// Mapping: links -> bodies (fixed joints give welded bodies, names kept); revolute -> hinge, prismatic ->
// slide (with their ranges); <inertial> -> <inertial>; collision shapes -> geoms in group 3 (box, sphere;
// a cylinder becomes a capsule of the same radius and length, a slightly larger volume); visual shapes ->
// non-colliding geoms in group 1; <mimic> -> a joint equality constraint; each link's contacts with its
// nearest colliding ancestor are excluded.
#include <tinyxml2.h>

#include <string>

#include "controller/kinematics/urdf_model.h"

namespace handover {

constexpr int kVisualGroup = 1;
constexpr int kCollisionGroup = 3;

// Appends the robot's body tree (rooted at the URDF root link, placed at the world origin) to the
// <worldbody> of `doc`'s <mujoco> root, and mimic joints to its <equality>; sets <compiler angle="radian"
// autolimits="true"> where the document does not say. Throws InputError for what MJCF cannot express
// here (meshes, floating joints) and for a document whose angles are in degrees.
// With `root_link`, only that link's subtree, its root at the world origin.
void appendUrdfRobot(const UrdfModel& urdf, tinyxml2::XMLDocument& doc, const std::string& root_link = "");

}  // namespace handover
