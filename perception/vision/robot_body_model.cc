#include "perception/vision/robot_body_model.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "controller/common/input_error.h"
#include "controller/geometry/primitive_distance.h"

namespace handover {
namespace {

Pose toPose(const urdf::Pose& p) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return T;
}

}  // namespace

RobotBodyModel::RobotBodyModel(const UrdfModel& urdf, const std::vector<std::string>& arm_joints) {
  // Depth-first over the tree, so that parents come before children.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add = [&](const urdf::LinkConstSharedPtr& link, int parent) {
    Link l;
    l.parent = parent;
    if (const urdf::JointSharedPtr& j = link->parent_joint) {
      l.T_parent_joint = toPose(j->parent_to_joint_origin_transform);
      l.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        const auto it = std::find(arm_joints.begin(), arm_joints.end(), j->name);
        if (it == arm_joints.end()) throw InputError(urdf.source, "joint '" + j->name + "'", "is not one of the arm's joints");
        l.motion = Link::kRevolute;
        l.q_index = static_cast<int>(it - arm_joints.begin());
      } else if (j->type == urdf::Joint::PRISMATIC) {
        l.motion = Link::kPrismatic;
        l.finger = true;
      } else if (j->type != urdf::Joint::FIXED) {
        throw InputError(urdf.source, "joint '" + j->name + "'", "only revolute, prismatic and fixed joints are supported");
      }
    }
    const int index = static_cast<int>(links_.size());
    links_.push_back(l);
    std::vector<std::pair<urdf::Pose, urdf::GeometrySharedPtr>> geometries;
    for (const auto& v : link->visual_array) geometries.emplace_back(v->origin, v->geometry);
    for (const auto& c : link->collision_array) geometries.emplace_back(c->origin, c->geometry);
    for (const auto& [origin, geometry] : geometries) {
      Shape s;
      s.link = index;
      s.T_link_shape = toPose(origin);
      switch (geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*geometry);
          s.kind = Shape::kBox;
          s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z) / 2;
          s.reach = s.size.norm();
          break;
        }
        case urdf::Geometry::SPHERE:
          s.kind = Shape::kSphere;
          s.size.x() = static_cast<const urdf::Sphere&>(*geometry).radius;
          s.reach = s.size.x();
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*geometry);
          s.kind = Shape::kCapsule;
          s.size = Eigen::Vector3d(c.radius, c.length / 2, 0);
          s.reach = c.radius + c.length / 2;
          break;
        }
        default:
          throw InputError(urdf.source, "link '" + link->name + "'", "mesh geometry is not supported");
      }
      shapes_.push_back(s);
    }
    for (const auto& child : link->child_links) add(child, index);
  };
  add(urdf.model->getRoot(), -1);
  if (shapes_.empty()) throw InputError(urdf.source, "", "no visual or collision shapes");
  // Each link's bounding sphere: around the centroid of its shapes' origins.
  for (size_t li = 0; li < links_.size(); ++li) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    int n = 0;
    for (const Shape& s : shapes_)
      if (s.link == static_cast<int>(li)) c += s.T_link_shape.translation(), ++n;
    if (n == 0) continue;
    c /= n;
    double r = 0;
    for (const Shape& s : shapes_)
      if (s.link == static_cast<int>(li)) r = std::max(r, (s.T_link_shape.translation() - c).norm() + s.reach);
    links_[li].bound_centre = c;
    links_[li].bound_radius = r;
  }
  T_base_shape_.resize(shapes_.size());
}

void RobotBodyModel::pose(const Vec7& q, double gripper_width) {
  for (Link& l : links_) {
    Pose motion = Pose::Identity();
    if (l.motion == Link::kRevolute) motion.linear() = Eigen::AngleAxisd(q[l.q_index], l.axis).toRotationMatrix();
    if (l.motion == Link::kPrismatic) motion.translation() = 0.5 * gripper_width * l.axis;
    const Pose T_parent = l.parent < 0 ? Pose::Identity() : links_[l.parent].T_base_link;
    l.T_base_link = T_parent * l.T_parent_joint * motion;
    l.bound_centre_base = l.T_base_link * l.bound_centre;
  }
  for (size_t i = 0; i < shapes_.size(); ++i) T_base_shape_[i] = links_[shapes_[i].link].T_base_link * shapes_[i].T_link_shape;
  // One sphere around all links' spheres (centre: their mean).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  int n = 0;
  for (const Link& l : links_)
    if (l.bound_radius >= 0) c += l.bound_centre_base, ++n;
  bound_centre_ = c / n;
  bound_radius_ = 0;
  for (const Link& l : links_)
    if (l.bound_radius >= 0) bound_radius_ = std::max(bound_radius_, (l.bound_centre_base - bound_centre_).norm() + l.bound_radius);
}

double RobotBodyModel::distance(const Eigen::Vector3d& p, double cutoff) const {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& s = shapes_[i];
    const Link& l = links_[s.link];
    if ((p - l.bound_centre_base).norm() - l.bound_radius > std::min(cutoff, best)) continue;
    const Pose& T = T_base_shape_[i];
    double d = 0;
    switch (s.kind) {
      case Shape::kBox: d = geometry::boxDistance(T, s.size, p); break;
      case Shape::kSphere: d = (p - T.translation()).norm() - s.size.x(); break;
      case Shape::kCapsule: {
        const Eigen::Vector3d half = T.linear().col(2) * s.size.y();
        d = geometry::capsuleDistance(T.translation() - half, T.translation() + half, s.size.x(), p);
        break;
      }
    }
    best = std::min(best, d);
  }
  return std::isfinite(best) ? best : cutoff;
}

}  // namespace handover
