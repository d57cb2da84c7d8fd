#include "sim/scenario/approach_clearance.h"

#include <algorithm>
#include <cstdio>

#include "controller/common/input_error.h"
#include "sim/scenario/human_motion.h"
#include "sim/scenario/shape_distance.h"

namespace handover {
namespace {

constexpr double kSamplePeriod = 0.01;  // s
constexpr double kTableClearance = 0.01;  // m, as checkClearOfTable at the handover pose

std::string at(double t) {
  char text[32];
  std::snprintf(text, sizeof text, " at %.2f s", t);
  return text;
}

}  // namespace

void checkApproachClear(const Scenario& s, const std::vector<Eigen::Vector4d>& robot_spheres,
                        const std::vector<std::string>& links) {
  const PosedHand hand(s.hand.posed(s.holdingWay().grip));
  const Pose T_palm_object = s.holdingWay().T_object_palm().inverse();
  // One pose: `key` and `when` (empty, or " at T s") name it in the error.
  auto check = [&](const Pose& T_world_palm, const std::string& key, const std::string& when) {
    const Pose T_world_object = T_world_palm * T_palm_object;
    const Pose T_palm_world = T_world_palm.inverse();
    if (s.object.lowestZ(T_world_object) < kTableClearance)
      throw InputError(s.source, key, "puts the object into the table top" + when);
    for (const HandPrimitive& p : hand.primitives())
      if (p.lowestZ(T_world_palm) < kTableClearance)
        throw InputError(s.source, key, "puts the human's " + p.name + " into the table top" + when);
    for (size_t i = 0; i < robot_spheres.size(); ++i) {
      const Eigen::Vector3d c = robot_spheres[i].head<3>();
      const double r = robot_spheres[i][3];
      const std::string link = i < links.size() ? links[i] : "the robot";
      if (hand.within(T_palm_world * c, r))
        throw InputError(s.source, key, "puts the human's hand into " + link + " of the robot at home" + when);
      if (objectWithin(s.object, T_world_object, c, r))
        throw InputError(s.source, key, "puts the object into " + link + " of the robot at home" + when);
    }
  };
  check(s.T_world_palm(), s.location.empty() ? "hand_position" : "location", "");
  const HumanMotion motion(s);
  const double end = motion.handoverPoseTime();
  const int samples = static_cast<int>(end / kSamplePeriod) + 1;
  for (int k = 0; k <= samples; ++k) {
    const double t = std::min(k * kSamplePeriod, end);
    check(motion.T_world_palm(t), t <= s.approach_start_s ? "rest_position" : "approach", at(t));  // still at rest
  }
  Pose rest = s.T_world_palm();  // also when the approach starts at once: the hand returns there
  rest.translation() = s.rest_position;
  check(rest, "rest_position", "");
}

}  // namespace handover
