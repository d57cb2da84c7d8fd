#pragma once
// Serial kinematic chain of the Panda arm, built from its URDF with urdfdom.
#include <array>
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "controller/kinematics/joint_limits.h"
#include "controller/kinematics/urdf_model.h"

namespace handover {

class KinematicChain {
 public:
  // The chain runs from `base_link` to `tip_link` and must contain exactly kDof revolute joints
  // (fixed joints are folded in). Throws InputError naming the file and the problem.
  static KinematicChain fromUrdfFile(const std::string& path, const std::string& base_link = "panda_link0",
                                     const std::string& tip_link = "panda_hand_tcp");
  static KinematicChain fromUrdf(const UrdfModel& urdf, const std::string& base_link = "panda_link0",
                                 const std::string& tip_link = "panda_hand_tcp");

  // Link frames along the chain: the base link first, the tip link last.
  int numFrames() const { return static_cast<int>(frames_.size()); }
  const std::string& frameName(int i) const { return frames_[i].name; }
  int frameIndex(const std::string& link_name) const;  // throws InputError for an unknown link
  const std::array<std::string, kDof>& jointNames() const { return joint_names_; }
  const JointLimits& limits() const { return limits_; }
  // The same chain with other limits (a real robot run at a fraction of its speed).
  KinematicChain withLimits(const JointLimits& limits) const {
    KinematicChain c = *this;
    c.limits_ = limits;
    return c;
  }

  // Fixed offset from the previous frame to this frame's joint, then rotation about `axis` by q[joint]
  // (joint -1: a fixed joint).
  struct Frame {
    std::string name;
    Eigen::Matrix3d R_parent;
    Eigen::Vector3d p_parent;
    int joint = -1;
    Eigen::Matrix3d axis_cross;  // [a]x, for Rodrigues' formula
    Eigen::Matrix3d axis_outer;  // a a^T
    Eigen::Vector3d axis;
    bool identity_parent = false;  // R_parent is the identity: no product
    bool axis_z = false;           // turns about its local z (the Panda's): two columns mixed, no Rodrigues
  };
  const Frame& frame(int i) const { return frames_[i]; }

  // Pose of every frame in the base frame; `T_base_frames` is resized to numFrames().
  void forward(const Vec7& q, std::vector<Pose>& T_base_frames) const;
  Pose tipPose(const Vec7& q) const;
  // Tip pose and geometric Jacobian of the tip in the base frame (rows: linear velocity, angular velocity).
  void tipPoseJacobian(const Vec7& q, Pose& T_base_tip, Mat6x7& J) const;

 private:
  KinematicChain() = default;

  std::vector<Frame> frames_;
  std::array<std::string, kDof> joint_names_;
  JointLimits limits_;
};

}  // namespace handover
