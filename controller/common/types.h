#pragma once
// Fixed-size types shared by the controller. Units SI, angles in radians.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace handover {

constexpr int kDof = 7;  // Panda arm joints

using Vec7 = Eigen::Matrix<double, kDof, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6x7 = Eigen::Matrix<double, 6, kDof>;  // rows: linear (0..2), angular (3..5)
using Pose = Eigen::Isometry3d;

}  // namespace handover
