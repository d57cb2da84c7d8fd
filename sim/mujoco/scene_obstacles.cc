#include "sim/mujoco/scene_obstacles.h"

#include <cmath>

#include "controller/common/input_error.h"

namespace handover {

BoxObstacle boxObstacleFromGeom(const World& world, const std::string& geom_name) {
  const int g = world.id(mjOBJ_GEOM, geom_name);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  if (m->geom_type[g] != mjGEOM_BOX) throw InputError("scene", "geom '" + geom_name + "'", "is not a box");
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  if (!R.isIdentity(1e-9)) throw InputError("scene", "geom '" + geom_name + "'", "is rotated; expected axis-aligned");
  BoxObstacle box;
  box.centre = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
  box.half_extents = Eigen::Map<const Eigen::Vector3d>(m->geom_size + 3 * g);
  return box;
}

}  // namespace handover
