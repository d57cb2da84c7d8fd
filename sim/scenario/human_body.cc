#include "sim/scenario/human_body.h"

#include "controller/common/yaml_reader.h"

namespace handover {

std::string humanBodyPath(const std::string& scenes_dir) { return scenes_dir + "/human/human.yaml"; }

std::string HumanBody::locationNames() const {
  std::string out;
  for (const auto& [name, p] : locations) out += (out.empty() ? "" : ", ") + name;
  return out;
}

HumanBody loadHumanBody(const std::string& path) {
  const YamlReader r = YamlReader::fromFile(path);
  HumanBody body;
  body.source = path;
  body.fingerprint = r.fingerprint();
  r.read("shoulder", body.shoulder);
  r.read("reach", body.reach, 0.3, 1.0);
  r.read("min_palm_height", body.min_palm_height, 0.0, 0.5);
  r.read("rest", body.rest);
  r.read("rest_at_handover_height", body.rest_at_handover_height);
  const YamlReader locations = r.child("locations");
  for (const std::string& name : locations.keys()) {
    Eigen::Vector3d p;
    locations.read(name, p);
    if (!body.canReach(p)) locations.fail(name, "outside the human's reach from the shoulder");
    body.locations[name] = p;
  }
  locations.finish();
  if (body.locations.empty()) r.fail("locations", "at least one location is needed");
  r.finish();
  return body;
}

}  // namespace handover
