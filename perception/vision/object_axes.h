#pragma once
// An object's axes from its seen surface normals, for closing a parallel gripper across faces. Where
// flat faces dominate (boxes, books, plates), the axes are the modes of the normals: the densest
// direction, then the densest among those perpendicular to it. The eigenvectors of the normals' scatter
// are no answer there: a box seen on three faces of similar area has a nearly isotropic scatter, whose
// eigenvectors are arbitrary mixtures of its faces' normals (diagonals through its corners). On curved
// objects without such modes (a cylinder's side, a banana) the scatter's eigenvectors are taken.
#include <vector>

#include "controller/common/types.h"

namespace handover {

struct ObjectAxesConfig {
  double cone_deg = 8;            // normals within this of a direction count for it (a flat face's
                                  // normals lie within a few degrees, a curved surface's spread)
  double first_support = 0.2;     // share of the normals the first mode needs
  double second_support = 0.08;   // share the second needs (among all normals)
  int max_samples = 256;          // normals tried as mode centres (evenly strided)
};

// Three orthonormal axes, the best supported first. Zero normals are ignored; fewer than three non-zero
// normals give the base axes.
std::vector<Eigen::Vector3d> objectAxes(const std::vector<Eigen::Vector3d>& normals, const ObjectAxesConfig& config = {});

}  // namespace handover
