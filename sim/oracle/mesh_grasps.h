#pragma once
// Antipodal grasps on a mesh object's triangles: points drawn on the surface by area (fixed seed), each
// paired with the surface its inward normal first meets; a pair whose normals are opposed within the
// friction cone and whose width fits the stroke is a contact pair. The pads close on the pair from
// `around` directions perpendicular to it, kept where the pair lies no deeper than the deepest of
// `depths` behind the approached surface, where the open gripper fits and where the gripper closed to
// just short of the pair touches nothing (the convex pieces): the pads, not a finger's side, meet it first.
#include <vector>

#include "sim/oracle/antipodal_grasps.h"

namespace handover {

constexpr int kMeshGraspSurfaceSamples = 800;
constexpr double kMeshGraspFrictionConeDeg = 15;  // half angle between a pad's normal and the opposite one
// m the convex pieces may be wider than the surface's pair where the fingers first meet them.
constexpr double kMeshGraspWidthSlack = 0.008;

std::vector<ObjectGrasp> sampleMeshGrasps(const ObjectSpec& object, const GripperGeometry& gripper, const GraspSamplingConfig& c);

}  // namespace handover
