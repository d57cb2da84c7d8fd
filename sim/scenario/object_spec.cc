#include "sim/scenario/object_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "controller/common/input_error.h"
#include "controller/common/yaml_reader.h"
#include "sim/scenario/mesh_object.h"

namespace handover {
namespace {

constexpr double kPi = 3.14159265358979323846;

double readPositive(const YamlReader& r, const std::string& key, double max) {
  if (!r.has(key)) r.fail(key, "missing");
  double v = 0;
  r.read(key, v, 1e-4, max);
  return v;
}

ObjectPart readPart(const YamlReader& r) {
  ObjectPart part;
  std::string shape;
  r.read("shape", shape);
  constexpr double kMaxSize = 0.5;  // m: anything larger is not a hand-held object
  if (shape == "capsule" && r.has("from")) {
    const Eigen::Vector3d a = r.vector3("from", -1, 1), b = r.vector3("to", -1, 1);
    const double radius = readPositive(r, "radius", kMaxSize);
    if ((b - a).norm() < 1e-4) r.fail("to", "must differ from 'from'");
    part.shape = ObjectPart::Shape::kCapsule;
    part.size = {radius, 0.5 * (b - a).norm(), 0};
    part.T_object_part.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
    part.T_object_part.translation() = 0.5 * (a + b);
  } else {
    if (shape == "box") {
      part.shape = ObjectPart::Shape::kBox;
      part.size = r.vector3("half_extents", 1e-4, kMaxSize);
    } else if (shape == "cylinder" || shape == "capsule") {
      part.shape = shape == "cylinder" ? ObjectPart::Shape::kCylinder : ObjectPart::Shape::kCapsule;
      part.size = {readPositive(r, "radius", kMaxSize), readPositive(r, "half_length", kMaxSize), 0};
    } else if (shape == "sphere") {
      part.shape = ObjectPart::Shape::kSphere;
      part.size = {readPositive(r, "radius", kMaxSize), 0, 0};
    } else {
      r.fail("shape", "expected box, cylinder, capsule or sphere, got '" + shape + "'");
    }
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), rpy_deg = Eigen::Vector3d::Zero();
    r.read("pos", pos, -1, 1);
    r.read("rpy_deg", rpy_deg, -360, 360);
    part.T_object_part.translation() = pos;
    part.T_object_part.linear() = rotationFromRpyDeg(rpy_deg);
  }
  r.finish();
  return part;
}

HoldingWay readHolding(const YamlReader& r) {
  HoldingWay h;
  r.read("name", h.name);
  if (h.name.empty()) r.fail("name", "missing");
  r.read("grip", h.grip);
  if (h.grip.empty()) r.fail("grip", "missing");
  h.contact = r.vector3("contact", -1, 1);
  h.palm_normal = r.vector3("palm_normal", -1, 1);
  h.fingers = r.vector3("fingers", -1, 1);
  if (h.palm_normal.norm() < 1e-6) r.fail("palm_normal", "must not be zero");
  if (h.fingers.cross(h.palm_normal).norm() < 1e-3 * h.fingers.norm() * h.palm_normal.norm())
    r.fail("fingers", "must not be parallel to palm_normal");
  r.read("standoff", h.standoff, 0, 0.3);
  r.read("object_rpy_deg", h.object_rpy_deg, -360, 360);
  r.finish();
  return h;
}

}  // namespace

Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d a = rpy_deg * (kPi / 180.0);
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double ObjectPart::volume() const {
  switch (shape) {
    case Shape::kBox: return 8 * size.x() * size.y() * size.z();
    case Shape::kCylinder: return kPi * size.x() * size.x() * 2 * size.y();
    case Shape::kCapsule: return kPi * size.x() * size.x() * (2 * size.y() + 4.0 / 3.0 * size.x());
    case Shape::kSphere: return 4.0 / 3.0 * kPi * std::pow(size.x(), 3);
    case Shape::kConvex: return hull->volume;
  }
  return 0;
}

double ObjectPart::lowestZ(const Pose& T_world_object) const {
  const Pose T = T_world_object * T_object_part;
  const double cz = T.translation().z();
  const Eigen::Matrix3d& R = T.linear();
  const double az = std::abs(R(2, 2));
  switch (shape) {
    case Shape::kBox:
      return cz - std::abs(R(2, 0)) * size.x() - std::abs(R(2, 1)) * size.y() - az * size.z();
    case Shape::kCylinder: return cz - az * size.y() - size.x() * std::sqrt(std::max(0.0, 1 - az * az));
    case Shape::kCapsule: return cz - az * size.y() - size.x();
    case Shape::kSphere: return cz - size.x();
    case Shape::kConvex: {
      double z = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : hull->vertices) z = std::min(z, (T * v).z());
      return z;
    }
  }
  return cz;
}

Pose HoldingWay::T_object_palm() const {
  const Eigen::Vector3d z = palm_normal.normalized();
  const Eigen::Vector3d x = (fingers - fingers.dot(z) * z).normalized();
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = contact - standoff * z;
  return T;
}

Eigen::Matrix3d HoldingWay::R_world_palm() const { return rotationFromRpyDeg(object_rpy_deg) * T_object_palm().linear(); }

const HoldingWay* ObjectSpec::findHolding(const std::string& holding_name) const {
  for (const HoldingWay& h : holdings)
    if (h.name == holding_name) return &h;
  return nullptr;
}

std::string ObjectSpec::holdingNames() const {
  std::string out;
  for (const HoldingWay& h : holdings) out += (out.empty() ? "" : ", ") + h.name;
  return out;
}

double ObjectSpec::lowestZ(const Pose& T_world_object) const {
  double z = T_world_object.translation().z();
  for (size_t i = 0; i < parts.size(); ++i) z = i == 0 ? parts[i].lowestZ(T_world_object) : std::min(z, parts[i].lowestZ(T_world_object));
  return z;
}

double ObjectSpec::boundingRadius() const {
  double r = 0;
  for (const ObjectPart& p : parts) {
    if (p.shape == ObjectPart::Shape::kConvex)
      for (const Eigen::Vector3d& v : p.hull->vertices) r = std::max(r, v.norm());
    else
      r = std::max(r, p.T_object_part.translation().norm() + p.size.norm());
  }
  return r;
}

namespace {

ObjectSpec readObjectSpec(const YamlReader& r) {
  ObjectSpec spec;
  spec.source = r.source();
  spec.fingerprint = r.fingerprint();
  spec.name = std::filesystem::path(spec.source).stem().string();
  r.read("rgba", spec.rgba, 0, 1);
  if (r.has("mesh")) {
    if (r.has("parts")) r.fail("parts", "give either parts or mesh, not both");
    readMeshObject(r, spec);
  } else {
    if (!r.has("mass")) r.fail("mass", "missing");
    r.read("mass", spec.mass, 0.001, 5.0);
    for (const YamlReader& part : r.list("parts")) spec.parts.push_back(readPart(part));
    if (spec.parts.empty()) r.fail("parts", "an object needs at least one part (or a mesh)");
  }
  for (const YamlReader& h : r.list("holdings")) {
    spec.holdings.push_back(readHolding(h));
    if (spec.findHolding(spec.holdings.back().name) != &spec.holdings.back())
      h.fail("name", "duplicate holding way '" + spec.holdings.back().name + "'");
  }
  if (spec.holdings.empty()) r.fail("holdings", "an object needs at least one holding way");
  if (spec.mesh) checkHoldingsOnSurface(spec);
  r.finish();
  return spec;
}

}  // namespace

ObjectSpec loadObjectSpecFile(const std::string& path) { return readObjectSpec(YamlReader::fromFile(path)); }

ObjectSpec loadObjectSpecText(const std::string& yaml, const std::string& source) {
  return readObjectSpec(YamlReader::fromString(yaml, source));
}

ObjectSpec loadObjectSpec(const std::string& scenes_dir, const std::string& name) {
  const std::string path = scenes_dir + "/objects/" + name + ".yaml";
  if (name.empty() || name.find('/') != std::string::npos || !std::filesystem::exists(path))
    throw InputError(scenes_dir + "/objects", name, "unknown object (known: " + [&] {
      std::string all;
      for (const std::string& n : objectNames(scenes_dir)) all += (all.empty() ? "" : ", ") + n;
      return all;
    }() + ")");
  return loadObjectSpecFile(path);
}

std::vector<std::string> objectNames(const std::string& scenes_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_dir + "/objects", ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace handover
