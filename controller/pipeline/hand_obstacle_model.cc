#include "controller/pipeline/hand_obstacle_model.h"

namespace handover {

HandObstacle handObstacle(const HandObservation& hand, const HandModelConfig& c) {
  HandObstacle h;
  h.centre = hand.p_base_hand;
  h.radius = c.palm_radius;
  if (hand.p_base_handtip) h.addCapsule({hand.p_base_hand, *hand.p_base_handtip, c.finger_radius});
  if (hand.p_base_thumb) h.addCapsule({hand.p_base_hand, *hand.p_base_thumb, c.thumb_radius});
  if (hand.p_base_wrist && hand.p_base_elbow) h.addCapsule({*hand.p_base_wrist, *hand.p_base_elbow, c.forearm_radius});
  return h;
}

}  // namespace handover
