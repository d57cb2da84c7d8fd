#include "sim/mjcf/handover_mjcf.h"

#include <sstream>

#include "sim/mjcf/human_names.h"
#include "sim/mjcf/mjcf_xml.h"

namespace handover {
namespace {

using mjcf::num;
using mjcf::vec;

std::string rgba(const std::array<double, 4>& c) {
  return num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + " " + num(c[3]);
}

const char* shapeName(ObjectPart::Shape s) {
  switch (s) {
    case ObjectPart::Shape::kBox: return "box";
    case ObjectPart::Shape::kCylinder: return "cylinder";
    case ObjectPart::Shape::kCapsule: return "capsule";
    case ObjectPart::Shape::kSphere: return "sphere";
    case ObjectPart::Shape::kConvex: return "mesh";
  }
  return "box";
}

std::string sizeText(const ObjectPart& p) {
  switch (p.shape) {
    case ObjectPart::Shape::kBox: return vec(p.size);
    case ObjectPart::Shape::kCylinder:
    case ObjectPart::Shape::kCapsule: return num(p.size.x()) + " " + num(p.size.y());
    case ObjectPart::Shape::kSphere:
    case ObjectPart::Shape::kConvex: return num(p.size.x());
  }
  return "";
}

std::string meshAsset(const std::string& name, const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<Eigen::Vector3i>& faces) {
  std::ostringstream x;
  x << "<mesh name='" << name << "' vertex='";
  for (size_t i = 0; i < vertices.size(); ++i) x << (i ? " " : "") << vec(vertices[i]);
  x << "' face='";
  for (size_t i = 0; i < faces.size(); ++i) x << (i ? " " : "") << faces[i].x() << ' ' << faces[i].y() << ' ' << faces[i].z();
  x << "'/>";
  return x.str();
}

// A mesh object: the surface as a visual geom that touches nothing, the convex pieces as collision geoms
// in group 3 (the camera renders groups 0-2), the inertia from the mesh itself.
std::string meshObjectMjcf(const ObjectSpec& object, const Pose& T_world_object) {
  const ObjectMesh& mesh = *object.mesh;
  std::ostringstream x;
  x << "<mujoco><asset>" << meshAsset("object_surface", mesh.surface->vertices, mesh.surface->faces);
  for (size_t i = 0; i < object.parts.size(); ++i)
    x << meshAsset("object_piece_" + std::to_string(i), object.parts[i].hull->vertices, object.parts[i].hull->faces);
  const Eigen::Matrix3d& I = mesh.inertia;
  x << "</asset><worldbody><body name='" << human::kObjectBody << "' pos='" << vec(T_world_object.translation())
    << "' quat='" << mjcf::quat(Eigen::Quaterniond(T_world_object.linear())) << "'>"
    << "<freejoint name='" << human::kObjectJoint << "'/>"
    << "<inertial pos='" << vec(mesh.centre_of_mass) << "' mass='" << num(object.mass) << "' fullinertia='" << num(I(0, 0))
    << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " " << num(I(0, 1)) << " " << num(I(0, 2)) << " " << num(I(1, 2)) << "'/>"
    << "<geom name='object_surface' type='mesh' mesh='object_surface' contype='0' conaffinity='0' rgba='" << rgba(object.rgba)
    << "'/>";
  for (size_t i = 0; i < object.parts.size(); ++i)
    // contype 3, conaffinity 2: every geom but the finger boxes, and the finger tiles (addFingerContactTiles).
    x << "<geom name='object_" << i << "' type='mesh' mesh='object_piece_" << i << "' group='3' contype='3' conaffinity='2' rgba='"
      << rgba(object.rgba) << "'/>";
  x << "</body></worldbody></mujoco>";
  return x.str();
}

}  // namespace

std::string objectMjcf(const ObjectSpec& object, const Pose& T_world_object) {
  if (object.mesh) return meshObjectMjcf(object, T_world_object);
  double volume = 0;
  for (const ObjectPart& p : object.parts) volume += p.volume();
  std::ostringstream x;
  x << "<mujoco><worldbody><body name='" << human::kObjectBody << "' pos='" << vec(T_world_object.translation())
    << "' quat='" << mjcf::quat(Eigen::Quaterniond(T_world_object.linear())) << "'>"
    << "<freejoint name='" << human::kObjectJoint << "'/>";
  for (size_t i = 0; i < object.parts.size(); ++i) {
    const ObjectPart& p = object.parts[i];
    x << "<geom name='object_" << i << "' type='" << shapeName(p.shape) << "' size='" << sizeText(p) << "' pos='"
      << vec(p.T_object_part.translation()) << "' quat='" << mjcf::quat(Eigen::Quaterniond(p.T_object_part.linear()))
      << "' mass='" << num(object.mass * p.volume() / volume) << "' rgba='" << rgba(object.rgba) << "'/>";
  }
  x << "</body></worldbody></mujoco>";
  return x.str();
}

std::string humanHandMjcf(const HandModel& hand, const std::string& grip, const Pose& T_world_palm) {
  std::ostringstream x;
  x << "<mujoco><worldbody><body name='" << human::kHandBody << "' mocap='true' pos='" << vec(T_world_palm.translation())
    << "' quat='" << mjcf::quat(Eigen::Quaterniond(T_world_palm.linear())) << "'>";
  for (const HandPrimitive& p : hand.posed(grip)) {
    x << "<geom name='human_" << p.name << "' rgba='" << rgba(hand.rgba) << "' ";
    if (p.is_box)
      x << "type='box' size='" << vec(p.half_extents) << "' pos='" << vec(p.centre) << "'/>";
    else
      x << "type='capsule' size='" << num(p.radius) << "' fromto='" << vec(p.from) << " " << vec(p.to) << "'/>";
  }
  x << "</body></worldbody><contact><exclude body1='" << human::kHandBody << "' body2='" << human::kObjectBody
    << "'/></contact></mujoco>";
  return x.str();
}

std::string gripWeldMjcf() {
  // A stiff weld (time constant 2 timesteps at 1 kHz): under gravity it sags by micrometres.
  std::ostringstream x;
  x << "<mujoco><equality><weld name='" << human::kGripWeld << "' body1='" << human::kHandBody << "' body2='"
    << human::kObjectBody << "' solref='0.002 1' solimp='0.99 0.999 0.001'/></equality></mujoco>";
  return x.str();
}

}  // namespace handover
