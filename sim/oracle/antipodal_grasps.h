#pragma once
// Antipodal grasps for the Panda gripper sampled on an object's true collision primitives, kept in the
// object frame: across every box, cylinder, capsule or sphere part thin enough for the 80 mm stroke,
// from each side, at several places along the part; on a mesh object, antipodal pairs on its triangles
// (mesh_grasps.h). Grasps whose open gripper would hit the object, or that close on nothing, are dropped.
// Deterministic (primitives: no random numbers; meshes: a fixed seed).
#include <vector>

#include "controller/common/config_fields.h"
#include "controller/common/types.h"
#include "perception/gripper_geometry.h"
#include "sim/scenario/object_spec.h"

namespace handover {

struct ObjectGrasp {
  Pose T_object_tcp = Pose::Identity();
  double score = 0;  // in [0, 1]: centred on the part and with room in the stroke scores higher
  double width = 0;  // m, the object's width between the pads
};

struct GraspSamplingConfig {
  double stroke_margin = 0.01;   // m: the object must be this much narrower than the open gripper
  // m the pads' middle goes past the surface it approaches: deep first; the shallow ones stay clear of a
  // hand holding the object lower down.
  std::vector<double> depths{0.02, 0.012};
  double clearance = 0.003;      // m between the open gripper and the object
  int positions = 5;             // along each part
  int around = 12;               // approach directions around round parts
  int max_grasps = 200;
};
void fields(ConfigFields& f, GraspSamplingConfig& c);

// The TCP frame at p approaching along `approach` (z), closing along `closing` (y, made orthogonal).
Pose tcpFrame(const Eigen::Vector3d& p, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing);
// Whether the gripper, open, at T_object_tcp keeps `clearance` from the object and has some of it between
// the pads' middles.
bool openGripperFits(const ObjectSpec& object, const Pose& T_object_tcp, const GripperGeometry& gripper,
                     const std::vector<Eigen::Vector3d>& open_points, double clearance);
// 0.4 + 0.35 quality + 0.25 room in the stroke, in [0, 1]: the score of every sampled grasp.
double graspScore(double quality, double width, const GripperGeometry& gripper);

std::vector<ObjectGrasp> sampleAntipodalGrasps(const ObjectSpec& object, const GripperGeometry& gripper = {},
                                               const GraspSamplingConfig& config = {});

}  // namespace handover
