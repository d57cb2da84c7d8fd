#include "controller/collision/collision_model.h"

#include <algorithm>

#include "controller/common/yaml_reader.h"

namespace handover {
namespace {

int linkIndex(const CollisionModel& model, const YAML::Node& name) {
  if (!name.IsScalar()) return -1;
  for (size_t i = 0; i < model.links.size(); ++i)
    if (model.links[i].name == name.Scalar()) return static_cast<int>(i);
  return -1;
}

}  // namespace

CollisionModel CollisionModel::fromYamlFile(const std::string& path, const KinematicChain& chain) {
  const YamlReader root = YamlReader::fromFile(path);
  const YamlReader links = root.child("links");
  std::vector<std::pair<int, std::string>> ordered;
  for (const std::string& name : links.keys()) {
    int frame = -1;
    for (int i = 0; i < chain.numFrames(); ++i)
      if (chain.frameName(i) == name) frame = i;
    if (frame < 0) links.fail(name, "not a link of the kinematic chain");
    ordered.emplace_back(frame, name);
  }
  std::sort(ordered.begin(), ordered.end());

  CollisionModel model;
  for (const auto& [frame, name] : ordered) {
    const YAML::Node list = links.raw(name);
    if (!list.IsSequence() || list.size() == 0) links.fail(name, "expected a list of [x, y, z, radius]");
    Link link;
    link.name = name;
    link.frame = frame;
    link.first = static_cast<int>(model.spheres.size());
    for (const YAML::Node& s : list) {
      Eigen::Vector4d v;
      bool ok = s.IsSequence() && s.size() == 4;
      for (int k = 0; ok && k < 4; ++k) ok = s[k].IsScalar() && YAML::convert<double>::decode(s[k], v[k]);
      if (!ok) links.fail(name, "each sphere is [x, y, z, radius] in metres");
      if (!(v[3] > 0 && v[3] < 1)) links.fail(name, "sphere radius must be in (0, 1) m");
      model.spheres.push_back(v);
    }
    link.count = static_cast<int>(model.spheres.size()) - link.first;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i = 0; i < link.count; ++i) c += model.spheres[link.first + i].head<3>();
    link.bound_centre = c / link.count;
    for (int i = 0; i < link.count; ++i) {
      const Eigen::Vector4d& s = model.spheres[link.first + i];
      link.bound_radius = std::max(link.bound_radius, (s.head<3>() - link.bound_centre).norm() + s[3]);
    }
    model.links.push_back(link);
  }
  links.finish();
  if (model.spheres.size() > kMaxSpheres || model.links.size() > kMaxLinks)
    root.fail("links", "at most 64 spheres on at most 10 links");

  const YAML::Node pairs = root.raw("self_collision_pairs");
  if (pairs) {
    if (!pairs.IsSequence()) root.fail("self_collision_pairs", "expected a list of [link, link]");
    for (const YAML::Node& p : pairs) {
      const int a = p.IsSequence() && p.size() == 2 ? linkIndex(model, p[0]) : -1;
      const int b = p.IsSequence() && p.size() == 2 ? linkIndex(model, p[1]) : -1;
      if (a < 0 || b < 0 || a == b)
        root.fail("self_collision_pairs", "each pair names two different links listed under 'links'");
      model.self_pairs.emplace_back(a, b);
    }
  }
  root.finish();
  return model;
}

void CollisionModel::place(const std::vector<Pose>& frames, std::vector<Eigen::Vector4d>& out) const {
  out.resize(spheres.size());
  for (const Link& link : links)
    for (int s = link.first; s < link.first + link.count; ++s) {
      out[s].head<3>() = frames[link.frame] * Eigen::Vector3d(spheres[s].head<3>());
      out[s][3] = spheres[s][3];
    }
}

}  // namespace handover
