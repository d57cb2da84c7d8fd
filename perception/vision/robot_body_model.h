#pragma once
// The robot's own shape at a joint state, for telling its pixels apart: every visual and collision
// primitive of the URDF's links (boxes, spheres; cylinders as the capsules the simulator draws),
// posed by forward kinematics of the URDF tree with the arm's joint positions and the gripper width.
// Knows the robot from its description only, as a real system would.
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "controller/kinematics/urdf_model.h"

namespace handover {

class RobotBodyModel {
 public:
  // `arm_joints` names the URDF joints that q holds, in order; prismatic finger joints (each at half the
  // gripper width) are found by their <mimic> partner or their being prismatic. Throws InputError for
  // a URDF without such joints or with meshes.
  RobotBodyModel(const UrdfModel& urdf, const std::vector<std::string>& arm_joints);

  // Poses every shape (call once per frame).
  void pose(const Vec7& q, double gripper_width);
  // Signed distance from a base-frame point to the robot's surface (negative inside); links whose
  // bounding sphere is farther than `cutoff` are skipped (the result is then at least cutoff).
  double distance(const Eigen::Vector3d& p_base, double cutoff = 0.05) const;
  // Centre and radius of a sphere around the whole posed robot (base frame).
  const Eigen::Vector3d& boundCentre() const { return bound_centre_; }
  double boundRadius() const { return bound_radius_; }
  int numShapes() const { return static_cast<int>(shapes_.size()); }

 private:
  struct Shape {
    enum Kind { kBox, kSphere, kCapsule } kind = kBox;
    int link = 0;
    Pose T_link_shape = Pose::Identity();
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box half extents; sphere radius; capsule radius, half length
    double reach = 0;                                // from the shape's origin to its farthest point
  };
  struct Link {
    int parent = -1;  // index into links_, -1 for the root
    Pose T_parent_joint = Pose::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    enum Motion { kFixed, kRevolute, kPrismatic } motion = kFixed;
    int q_index = -1;        // arm joint, for revolute
    bool finger = false;     // prismatic: half the gripper width
    Pose T_base_link = Pose::Identity();
    Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();  // link frame
    double bound_radius = -1;                                // < 0: no shapes
    Eigen::Vector3d bound_centre_base = Eigen::Vector3d::Zero();
  };
  std::vector<Link> links_;  // parents before children
  std::vector<Shape> shapes_;
  std::vector<Pose> T_base_shape_;
  Eigen::Vector3d bound_centre_ = Eigen::Vector3d::Zero();
  double bound_radius_ = 0;
};

}  // namespace handover
