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
  const HumanMotion motion(s);
  const PosedHand hand(s.hand.posed(s.holdingWay().grip));
  const Pose T_palm_object = s.holdingWay().T_object_palm().inverse();
  const double end = motion.handoverPoseTime();
  const int samples = static_cast<int>(end / kSamplePeriod) + 1;
  for (int k = 0; k <= samples; ++k) {
    const double t = std::min(k * kSamplePeriod, end);
    const Pose T_world_palm = motion.T_world_palm(t);
    const Pose T_world_object = T_world_palm * T_palm_object;
    const Pose T_palm_world = T_world_palm.inverse();
    const std::string key = t <= s.approach_start_s ? "rest_position" : "approach";  // still at rest
    if (s.object.lowestZ(T_world_object) < kTableClearance)
      throw InputError(s.source, key, "the object passes into the table top" + at(t));
    for (const HandPrimitive& p : hand.primitives())
      if (p.lowestZ(T_world_palm) < kTableClearance)
        throw InputError(s.source, key, "the human's " + p.name + " passes into the table top" + at(t));
    for (size_t i = 0; i < robot_spheres.size(); ++i) {
      const Eigen::Vector3d c = robot_spheres[i].head<3>();
      const double r = robot_spheres[i][3];
      const std::string link = i < links.size() ? links[i] : "the robot";
      if (hand.within(T_palm_world * c, r))
        throw InputError(s.source, key, "the human's hand passes into " + link + " of the robot at home" + at(t));
      if (objectDistance(s.object, T_world_object, c) < r)
        throw InputError(s.source, key, "the object passes into " + link + " of the robot at home" + at(t));
    }
  }
}

}  // namespace handover
