#include "sim/scenario/scenario.h"

#include <algorithm>
#include <filesystem>

#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"
#include "controller/common/yaml_reader.h"
#include "sim/scenario/holding_contact.h"

namespace handover {
namespace {

void checkClearOfTable(const Scenario& s, const YamlReader& r, const std::string& key) {
  const Pose T_palm = s.T_world_palm();
  const double object_z = s.object.lowestZ(s.T_world_object());
  if (object_z < 0.01) r.fail(key, "puts the object " + std::to_string(-100 * (object_z - 0.01)).substr(0, 4) +
                                       " cm into the table top (holding '" + s.holding + "')");
  for (const HandPrimitive& p : s.hand.posed(s.holdingWay().grip)) {
    if (p.lowestZ(T_palm) < 0.01) r.fail(key, "puts the human's " + p.name + " into the table top (holding '" + s.holding + "')");
  }
}

Scenario readScenario(const YamlReader& r, const std::string& scenes_dir) {
  Scenario s;
  s.source = r.source();
  s.name = std::filesystem::path(s.source).stem().string();
  r.read("description", s.description);
  s.hand = loadHandModel(handModelPath(scenes_dir));
  s.body = loadHumanBody(humanBodyPath(scenes_dir));

  std::string object;
  r.read("object", object);
  if (object.empty()) r.fail("object", "missing");
  if (std::filesystem::path(object).extension() == ".yaml") {  // an object file, relative to this scenario
    const std::filesystem::path path = std::filesystem::path(s.source).parent_path() / object;
    if (!std::filesystem::is_regular_file(path)) r.fail("object", "object file '" + path.string() + "' not found");
    s.object = loadObjectSpecFile(path.string());
  } else {
    const auto known = objectNames(scenes_dir);
    if (std::find(known.begin(), known.end(), object) == known.end()) {
      std::string list;
      for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
      r.fail("object", "unknown object '" + object + "' (known: " + list + "; or an object file NAME.yaml beside the scenario)");
    }
    s.object = loadObjectSpec(scenes_dir, object);
  }
  s.fingerprint = fnv1a(fingerprintHex(s.body.fingerprint),
                        fnv1a(fingerprintHex(s.hand.fingerprint), fnv1a(fingerprintHex(s.object.fingerprint), r.fingerprint())));
  for (const HoldingWay& h : s.object.holdings) {
    if (!s.hand.hasGrip(h.grip))
      throw InputError(s.object.source, "holdings." + h.name + ".grip",
                       "unknown grip '" + h.grip + "' (known: " + s.hand.gripNames() + ")");
  }
  checkHoldingsOnObject(s.hand, s.object);
  s.holding = s.object.holdings.front().name;
  r.read("holding", s.holding);
  if (!s.object.findHolding(s.holding))
    r.fail("holding", "object '" + object + "' has no holding way '" + s.holding + "' (known: " + s.object.holdingNames() + ")");

  const bool by_location = r.has("location"), by_position = r.has("hand_position");
  if (by_location == by_position) r.fail(by_location ? "hand_position" : "location", "give exactly one of location and hand_position");
  const std::string where = by_location ? "location" : "hand_position";
  if (by_location) {
    r.read("location", s.location);
    const auto it = s.body.locations.find(s.location);
    if (it == s.body.locations.end())
      r.fail("location", "unknown location '" + s.location + "' (known: " + s.body.locationNames() + ")");
    s.hand_position = it->second;
  } else {
    r.read("hand_position", s.hand_position);
  }
  if (!s.body.canReach(s.hand_position))
    r.fail(where, "out of the human's reach: " + std::to_string((s.hand_position - s.body.shoulder).norm()).substr(0, 5) +
                      " m from the shoulder, reach " + std::to_string(s.body.reach).substr(0, 4) + " m");
  if (s.hand_position.z() < s.body.min_palm_height) r.fail(where, "the hand must be above the table top");

  s.R_world_palm = s.holdingWay().R_world_palm();
  if (r.has("hand_rpy_deg")) {
    Eigen::Vector3d rpy;
    r.read("hand_rpy_deg", rpy);
    s.R_world_palm = rotationFromRpyDeg(rpy);
  }
  checkClearOfTable(s, r, r.has("hand_rpy_deg") ? "hand_rpy_deg" : where);

  s.rest_position = s.body.rest;
  if (s.body.rest_at_handover_height) s.rest_position.z() = s.hand_position.z();
  r.read("rest_position", s.rest_position);
  if ((s.rest_position - s.body.shoulder).norm() > s.body.reach) r.fail("rest_position", "out of the human's reach");
  if (s.rest_position.z() < s.body.min_palm_height) r.fail("rest_position", "the hand must be above the table top");

  if (r.has("approach")) {
    const YamlReader a = r.child("approach");
    a.read("start_s", s.approach_start_s, 0, 60);
    a.read("duration_s", s.approach_duration_s, 0, 10);  // 0: already at the handover pose
    a.finish();
  }
  r.read("rotate_deg", s.rotate_deg, -180, 180);
  r.read("rotate_duration_s", s.rotate_duration_s, 0.1, 10);
  r.read("tremor_m", s.tremor_m, 0, 0.02);
  if (r.has("push")) {
    const YamlReader p = r.child("push");
    p.read("distance_m", s.push_distance_m, 0, 0.1);
    p.read("duration_s", s.push_duration_s, 0.05, 2);
    p.finish();
  }
  if (r.has("withdraw")) {
    const YamlReader w = r.child("withdraw");
    double at = 0;
    if (!w.has("at_s")) w.fail("at_s", "missing");
    w.read("at_s", at, 0, 600);
    s.withdraw_at_s = at;
    w.read("duration_s", s.withdraw_duration_s, 0.2, 10);
    w.finish();
  }
  if (r.has("let_go_at_s")) {
    double at = 0;
    r.read("let_go_at_s", at, 0, 600);
    s.let_go_at_s = at;
  }
  if (r.has("retreat")) {
    const YamlReader t = r.child("retreat");
    t.read("delay_s", s.retreat_delay_s, 0, 10);
    t.read("duration_s", s.retreat_duration_s, 0.2, 10);
    t.read("clearance_m", s.retreat_clearance_m, 0, 0.3);
    t.read("aside_m", s.retreat_aside_m, 0, 0.3);
    t.finish();
  }
  int seed = static_cast<int>(s.seed);
  r.read("seed", seed, 0, 1 << 30);
  s.seed = static_cast<uint64_t>(seed);
  r.finish();
  return s;
}

}  // namespace

void Scenario::checkTimesWithin(double limit) const {
  const std::string why = "at or after the episode's time limit (" + std::to_string(limit).substr(0, 5) + " s)";
  if (approach_start_s + approach_duration_s >= limit) throw InputError(source, "approach", "the handover pose is reached " + why);
  if (withdraw_at_s && *withdraw_at_s >= limit) throw InputError(source, "withdraw.at_s", why);
  if (let_go_at_s && *let_go_at_s >= limit) throw InputError(source, "let_go_at_s", why);
}

Pose Scenario::T_world_palm() const {
  Pose T = Pose::Identity();
  T.linear() = R_world_palm;
  T.translation() = hand_position;
  return T;
}

Pose Scenario::T_world_object() const { return T_world_palm() * holdingWay().T_object_palm().inverse(); }

Scenario loadScenario(const std::string& path, const std::string& scenes_dir) {
  return readScenario(YamlReader::fromFile(path), scenes_dir);
}

Scenario loadScenarioText(const std::string& yaml, const std::string& source, const std::string& scenes_dir) {
  return readScenario(YamlReader::fromString(yaml, source), scenes_dir);
}

}  // namespace handover
