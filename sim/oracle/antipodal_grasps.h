#pragma once
// Antipodal grasps for the Panda gripper sampled on an object's true collision primitives, kept in the
// object frame: across every box, cylinder, capsule or sphere part thin enough for the 80 mm stroke,
// from each side, at several places along the part. Grasps whose open gripper would hit the object, or
// that close on nothing, are dropped. Deterministic (no random numbers).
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

std::vector<ObjectGrasp> sampleAntipodalGrasps(const ObjectSpec& object, const GripperGeometry& gripper = {},
                                               const GraspSamplingConfig& config = {});

}  // namespace handover
