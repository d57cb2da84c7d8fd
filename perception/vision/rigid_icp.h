#pragma once
// Rigid ICP: the motion M (base frame) that carries `source` onto `target`, from an initial guess, with
// correspondences to the nearest target point within `max_distance`. With the target's normals it
// minimises point-to-plane distances (linearised, one 6x6 solve per iteration): surfaces may slide
// along themselves to align, which point-to-point ICP does only in many small steps.
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct IcpResult {
  Pose motion = Pose::Identity();
  double rms = 0;      // m, over the matched points of the last iteration
  int matched = 0;
  bool converged = false;  // enough matches and the last step under 0.1 mm and 0.1 mrad
};

IcpResult alignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                     const Pose& initial, double max_distance, int iterations,
                     const std::vector<Eigen::Vector3d>* target_normals = nullptr);

// The rigid transform minimising sum |R a_i + t - b_i|^2 (Kabsch, reflection-free).
Pose kabsch(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

}  // namespace handover
