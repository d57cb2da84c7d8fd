#pragma once
// The robot as spheres fixed to its links, for the MPC's collision costs.
#include <string>
#include <utility>
#include <vector>

#include "controller/kinematics/kinematic_chain.h"

namespace handover {

struct CollisionModel {
  static constexpr int kMaxSpheres = 64;
  static constexpr int kMaxLinks = 10;

  struct Link {
    std::string name;
    int frame = 0;                 // index in the kinematic chain
    int first = 0, count = 0;      // its spheres
    Eigen::Vector3d bound_centre;  // a sphere enclosing all of them, in the link frame
    double bound_radius = 0;
  };
  std::vector<Link> links;                      // in chain order
  std::vector<Eigen::Vector4d> spheres;         // link frame x, y, z, radius
  std::vector<std::pair<int, int>> self_pairs;  // indices into links

  // Reads scenes/panda/collision_spheres.yaml; link names must be on `chain`.
  static CollisionModel fromYamlFile(const std::string& path, const KinematicChain& chain);

  // Every sphere in the base frame (centre, radius), from the chain's frames (KinematicChain::forward);
  // `out` is resized to spheres.size().
  void place(const std::vector<Pose>& frames, std::vector<Eigen::Vector4d>& out) const;
};

}  // namespace handover
