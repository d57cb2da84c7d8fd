#pragma once
// How a holding way puts the hand on its object: the gap between the posed hand (palm box, finger and
// forearm capsules) and the object's parts, from points sampled over the hand's surface. A holding way
// whose hand does not touch its object (the object would float beside the hand) or holds it with the
// palm inside it is a mistake of the object file, not a test of the robot.
#include <string>

#include "sim/scenario/hand_model.h"
#include "sim/scenario/object_spec.h"

namespace handover {

struct HoldingContact {
  double nearest_gap_m = 0;  // smallest gap between the hand's surface and the object (< 0: inside it)
  std::string nearest;       // the hand primitive there
};

HoldingContact holdingContact(const HandModel& hand, const ObjectSpec& object, const HoldingWay& holding);

// The hand must hold its object: touch it (the shipped holdings come within 4.4 mm) with the palm's
// centre outside it (the shipped ones are 2 mm or more outside); else the object would float beside
// the hand or sit in it. Every holding way checked; InputError naming the object file and
// holdings.NAME.
constexpr double kMaxHoldingGap = 0.01;
void checkHoldingsOnObject(const HandModel& hand, const ObjectSpec& object);

}  // namespace handover
