#include "sim/scenario/hand_model.h"

#include <algorithm>

#include "controller/common/input_error.h"
#include "controller/common/yaml_reader.h"
#include "sim/scenario/object_spec.h"

namespace handover {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

FingerModel readFinger(const YamlReader& r, const std::string& name) {
  FingerModel f;
  f.name = name;
  f.base = r.vector3("base", -0.2, 0.2);
  r.read("base_rpy_deg", f.base_rpy_deg, -180, 180);
  const Eigen::Vector3d lengths = r.vector3("lengths", 0.005, 0.1);
  f.lengths = {lengths.x(), lengths.y(), lengths.z()};
  r.read("radius", f.radius, 0.003, 0.02);
  r.finish();
  return f;
}

}  // namespace

double HandPrimitive::lowestZ(const Pose& T_world_palm) const {
  if (is_box) return (T_world_palm * centre).z() - (T_world_palm.linear().cwiseAbs() * half_extents).z();
  return std::min((T_world_palm * from).z(), (T_world_palm * to).z()) - radius;
}

std::string handModelPath(const std::string& scenes_dir) { return scenes_dir + "/human/hand.yaml"; }

std::string HandModel::gripNames() const {
  std::string out;
  for (const auto& [name, grip] : grips) out += (out.empty() ? "" : ", ") + name;
  return out;
}

double HandModel::length() const {
  const FingerModel& middle = fingers[2];
  return palm_half_extents.x() + middle.base.x() + middle.lengths[0] + middle.lengths[1] + middle.lengths[2] +
         middle.radius * 0.81;
}

std::vector<HandPrimitive> HandModel::posed(const std::string& grip_name) const {
  const auto it = grips.find(grip_name);
  if (it == grips.end()) throw InputError(source, "grips", "unknown grip '" + grip_name + "' (known: " + gripNames() + ")");
  const Grip& grip = it->second;
  std::vector<HandPrimitive> out;
  const Eigen::Vector3d& h = palm_half_extents;
  HandPrimitive palm;
  palm.name = "palm";
  palm.is_box = true;
  palm.half_extents = h;
  palm.centre = {0, 0, -h.z()};  // the palmar surface is the plane z = 0
  out.push_back(palm);
  HandPrimitive forearm;
  forearm.name = "forearm";
  forearm.from = {-h.x() + forearm_radius, 0, -h.z()};
  forearm.to = {-h.x() - forearm_length, 0, -h.z()};
  forearm.radius = forearm_radius;
  out.push_back(forearm);

  for (int f = 0; f < 5; ++f) {
    const FingerModel& finger = fingers[f];
    const FingerPose& pose = grip[f];
    Pose T = Pose::Identity();
    T.translation() = finger.base;
    T.linear() = rotationFromRpyDeg(finger.base_rpy_deg) *
                 Eigen::AngleAxisd(pose[0] * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    double radius = finger.radius;
    for (int s = 0; s < 3; ++s) {
      // Flexion turns the finger's x toward the palm's side (+z): a negative rotation about y.
      T.linear() = T.linear() * Eigen::AngleAxisd(-pose[s + 1] * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix();
      HandPrimitive seg;
      seg.name = finger.name + std::to_string(s + 1);
      seg.from = T.translation();
      T.translation() += T.linear().col(0) * finger.lengths[s];
      seg.to = T.translation();
      seg.radius = radius;
      out.push_back(seg);
      radius *= 0.9;
    }
  }
  return out;
}

HandModel loadHandModel(const std::string& path) {
  const YamlReader r = YamlReader::fromFile(path);
  HandModel hand;
  hand.source = path;
  hand.fingerprint = r.fingerprint();
  hand.palm_half_extents = r.vector3("palm_half_extents", 0.005, 0.1);
  const YamlReader forearm = r.child("forearm");
  forearm.read("length", hand.forearm_length, 0.05, 0.5);
  forearm.read("radius", hand.forearm_radius, 0.01, 0.06);
  forearm.finish();
  r.read("rgba", hand.rgba, 0, 1);
  const YamlReader fingers = r.child("fingers");
  for (int f = 0; f < 5; ++f) hand.fingers[f] = readFinger(fingers.child(HandModel::kFingerNames[f]), HandModel::kFingerNames[f]);
  fingers.finish();
  const YamlReader grips = r.child("grips");
  for (const std::string& name : grips.keys()) {
    const YamlReader g = grips.child(name);
    Grip grip{};
    for (int f = 0; f < 5; ++f) {
      if (!g.has(HandModel::kFingerNames[f])) g.fail(HandModel::kFingerNames[f], "missing");
      std::vector<double> v;
      g.read(HandModel::kFingerNames[f], v, 4, -120, 120);
      if (v.size() != 4) g.fail(HandModel::kFingerNames[f], "expected [abduction, flexion1, flexion2, flexion3] in degrees");
      std::copy(v.begin(), v.end(), grip[f].begin());
    }
    g.finish();
    hand.grips[name] = grip;
  }
  if (hand.grips.empty()) r.fail("grips", "at least one grip is needed");
  r.finish();
  return hand;
}

}  // namespace handover
