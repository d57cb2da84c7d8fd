#pragma once
// Volume, centre of mass and inertia of the solid a closed mesh bounds, at unit density: exact for the
// polyhedron (Eberly, "Polyhedral Mass Properties (Revisited)", integrals over the faces by divergence).
#include "sim/mesh/triangle_mesh.h"

namespace handover {

struct MassProperties {
  double volume = 0;                                     // m^3; negative if the faces wind inward
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();    // m, mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     // kg m^2 per kg/m^3 of density, about the centroid
};

MassProperties massProperties(const TriangleMesh& mesh);

}  // namespace handover
