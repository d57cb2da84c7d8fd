#pragma once
// Names shared by the human-side MJCF (handover_mjcf.cc) and the code that drives and watches it.
namespace handover::human {

constexpr const char* kHandBody = "human_hand";    // mocap body: palm, fingers and forearm
constexpr const char* kObjectBody = "object";      // the handed-over object, a free body
constexpr const char* kObjectJoint = "object_free";
constexpr const char* kGripWeld = "human_grip";    // weld equality: the human holding the object
constexpr const char* kTableBody = "table";
constexpr const char* kFloorGeom = "floor";

}  // namespace handover::human
