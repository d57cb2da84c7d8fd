#include "sim/scenario/holding_contact.h"

#include <algorithm>
#include <limits>
#include <string>

#include "controller/common/input_error.h"

#include "sim/scenario/shape_distance.h"

namespace handover {

HoldingContact holdingContact(const HandModel& hand, const ObjectSpec& object, const HoldingWay& holding) {
  // In the palm frame: the object sits at T_palm_object.
  const Pose T_palm_object = holding.T_object_palm().inverse();
  HoldingContact c;
  c.nearest_gap_m = std::numeric_limits<double>::infinity();
  auto sample = [&](const HandPrimitive& h, const Eigen::Vector3d& p, double radius) {
    const double gap = objectDistance(object, T_palm_object, p) - radius;
    if (gap < c.nearest_gap_m) c.nearest_gap_m = gap, c.nearest = h.name;
  };
  constexpr int kSteps = 8;
  for (const HandPrimitive& h : hand.posed(holding.grip)) {
    if (h.is_box) {  // a grid over each face
      for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2)
          for (int i = 0; i <= kSteps; ++i)
            for (int j = 0; j <= kSteps; ++j) {
              Eigen::Vector3d u;
              u[axis] = sign;
              u[(axis + 1) % 3] = -1 + 2.0 * i / kSteps;
              u[(axis + 2) % 3] = -1 + 2.0 * j / kSteps;
              sample(h, h.centre + h.half_extents.cwiseProduct(u), 0);
            }
    } else {  // along the axis, the radius taken off
      for (int i = 0; i <= kSteps; ++i) sample(h, h.from + (h.to - h.from) * (double(i) / kSteps), h.radius);
    }
  }
  return c;
}

void checkHoldingsOnObject(const HandModel& hand, const ObjectSpec& object) {
  const std::string placed = " (contact, palm_normal and standoff place the palm)";
  for (const HoldingWay& h : object.holdings) {
    const std::string key = "holdings." + h.name;
    const HoldingContact c = holdingContact(hand, object, h);
    if (c.nearest_gap_m > kMaxHoldingGap)
      throw InputError(object.source, key, "the hand does not touch the object: " + std::to_string(c.nearest_gap_m).substr(0, 5) +
                                               " m between them, more than " + std::to_string(kMaxHoldingGap).substr(0, 4) + " m" + placed);
    const double centre = objectDistance(object, h.T_object_palm().inverse(), Eigen::Vector3d::Zero());
    if (centre < 0)
      throw InputError(object.source, key, "the palm's centre is " + std::to_string(-centre).substr(0, 5) + " m inside the object" + placed);
  }
}

}  // namespace handover
