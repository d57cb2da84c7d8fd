#pragma once
// The scripted human's hand and forearm (scenes/human/hand.yaml): a palm, five jointed fingers and a
// forearm, posed by named grips. Forward kinematics of the finger chains turns a grip into rigid
// primitives in the palm frame (see HoldingWay for the frame). The scripted human does not yield to the
// robot, so in MuJoCo the posed hand is one kinematic (mocap) body.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct FingerModel {
  std::string name;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();           // palm frame, m: the first joint
  Eigen::Vector3d base_rpy_deg = Eigen::Vector3d::Zero();   // straight finger points along the base's x
  std::array<double, 3> lengths{};                          // m, proximal to distal segment
  double radius = 0.009;                                    // m, proximal; each segment 10% thinner
};

// Joint angles in degrees per finger: abduction about the base z, then three flexions toward the palm.
using FingerPose = std::array<double, 4>;
using Grip = std::array<FingerPose, 5>;

struct HandPrimitive {
  std::string name;
  bool is_box = false;                       // else a capsule
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // box, palm frame
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  // capsule, palm frame
  double radius = 0;                         // capsule

  // Height of its lowest point with the palm at T_world_palm.
  double lowestZ(const Pose& T_world_palm) const;
};

struct HandModel {
  static constexpr std::array<const char*, 5> kFingerNames{"thumb", "index", "middle", "ring", "little"};
  std::string source;
  std::uint64_t fingerprint = 0;  // of the file's text
  Eigen::Vector3d palm_half_extents{0.048, 0.042, 0.014};  // x along the fingers, z the thickness
  double forearm_length = 0.26, forearm_radius = 0.03;
  std::array<FingerModel, 5> fingers;
  std::map<std::string, Grip> grips;
  std::array<double, 4> rgba{0.86, 0.68, 0.56, 1};

  bool hasGrip(const std::string& name) const { return grips.count(name) > 0; }
  std::string gripNames() const;
  // Palm box, forearm and every finger segment for a grip, in the palm frame. Throws for an unknown grip.
  std::vector<HandPrimitive> posed(const std::string& grip) const;
  // Wrist crease to the straight middle fingertip, m.
  double length() const;
};

HandModel loadHandModel(const std::string& path);
std::string handModelPath(const std::string& scenes_dir);

}  // namespace handover
