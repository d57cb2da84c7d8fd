#include "sim/scenario/shape_distance.h"

#include <limits>

#include "controller/geometry/primitive_distance.h"

namespace handover {

double objectDistance(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_object.inverse() * p_world;
  double best = std::numeric_limits<double>::infinity();
  for (const ObjectPart& part : object.parts) {
    const Pose& T = part.T_object_part;
    double d = 0;
    switch (part.shape) {
      case ObjectPart::Shape::kBox: d = geometry::boxDistance(T, part.size, p); break;
      case ObjectPart::Shape::kCylinder: d = geometry::cylinderDistance(T, part.size.x(), part.size.y(), p); break;
      case ObjectPart::Shape::kCapsule: {
        const Eigen::Vector3d axis = T.linear().col(2) * part.size.y();
        d = geometry::capsuleDistance(T.translation() - axis, T.translation() + axis, part.size.x(), p);
        break;
      }
      case ObjectPart::Shape::kSphere: d = (p - T.translation()).norm() - part.size.x(); break;
    }
    best = std::min(best, d);
  }
  return best;
}

double handDistance(const std::vector<HandPrimitive>& hand, const Pose& T_world_palm, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_palm.inverse() * p_world;
  double best = std::numeric_limits<double>::infinity();
  for (const HandPrimitive& h : hand) {
    Pose T = Pose::Identity();
    T.translation() = h.centre;
    best = std::min(best, h.is_box ? geometry::boxDistance(T, h.half_extents, p) : geometry::capsuleDistance(h.from, h.to, h.radius, p));
  }
  return best;
}

}  // namespace handover
