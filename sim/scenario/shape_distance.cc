#include "sim/scenario/shape_distance.h"

#include <algorithm>
#include <limits>

#include "controller/geometry/primitive_distance.h"

namespace handover {

namespace {

double primitiveDistance(const HandPrimitive& h, const Eigen::Vector3d& p) {
  if (!h.is_box) return geometry::capsuleDistance(h.from, h.to, h.radius, p);
  Pose T = Pose::Identity();
  T.translation() = h.centre;
  return geometry::boxDistance(T, h.half_extents, p);
}

}  // namespace

double objectDistance(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_object.inverse() * p_world;
  double best = std::numeric_limits<double>::infinity();
  for (const ObjectPart& part : object.parts) {
    const Pose& T = part.T_object_part;
    double d = 0;
    switch (part.shape) {
      case ObjectPart::Shape::kConvex:
        // The bounding sphere first: most points are far from most pieces of a mesh.
        if ((p - part.hull->centre).norm() - part.hull->radius >= best) continue;
        d = part.hull->signedDistance(p);
        break;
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

bool objectWithin(const ObjectSpec& object, const Pose& T_world_object, const Eigen::Vector3d& p_world, double d) {
  if (!object.mesh) return objectDistance(object, T_world_object, p_world) < d;
  const Eigen::Vector3d p = T_world_object.inverse() * p_world;
  for (const ObjectPart& part : object.parts)
    if (part.hull->within(p, d)) return true;
  return false;
}

double handDistance(const std::vector<HandPrimitive>& hand, const Pose& T_world_palm, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_palm.inverse() * p_world;
  double best = std::numeric_limits<double>::infinity();
  for (const HandPrimitive& h : hand) best = std::min(best, primitiveDistance(h, p));
  return best;
}

PosedHand::PosedHand(std::vector<HandPrimitive> primitives) : primitives_(std::move(primitives)) {
  for (const HandPrimitive& h : primitives_) {
    Eigen::Vector4d b;
    if (h.is_box) {
      b.head<3>() = h.centre;
      b[3] = h.half_extents.norm();
    } else {
      b.head<3>() = 0.5 * (h.from + h.to);
      b[3] = 0.5 * (h.to - h.from).norm() + h.radius;
    }
    bounds_.push_back(b);
  }
  for (const Eigen::Vector4d& b : bounds_) whole_.head<3>() += b.head<3>() / static_cast<double>(bounds_.size());
  for (const Eigen::Vector4d& b : bounds_) whole_[3] = std::max(whole_[3], (b.head<3>() - whole_.head<3>()).norm() + b[3]);
}

uint64_t PosedHand::near(const Eigen::Vector3d& c, double radius, double d) const {
  if ((c - whole_.head<3>()).norm() - whole_[3] - radius >= d) return 0;
  if (primitives_.size() > 64) return kAll;  // one bit per primitive
  uint64_t mask = 0;
  for (size_t i = 0; i < primitives_.size(); ++i)
    if ((c - bounds_[i].head<3>()).norm() - bounds_[i][3] - radius < d) mask |= uint64_t{1} << i;
  return mask;
}

bool PosedHand::within(const Eigen::Vector3d& p, double d, uint64_t mask) const {
  if (mask == 0) return false;
  if ((p - whole_.head<3>()).norm() - whole_[3] >= d) return false;  // most points: far from the whole hand
  for (size_t i = 0; i < primitives_.size(); ++i) {
    if (i < 64 && !(mask >> i & 1)) continue;  // the whole ball is d or more from this primitive's sphere
    // Outside the bounding sphere by d or more: the primitive, inside it, is at least as far.
    if ((p - bounds_[i].head<3>()).norm() - bounds_[i][3] >= d) continue;
    if (primitiveDistance(primitives_[i], p) < d) return true;
  }
  return false;
}

}  // namespace handover
