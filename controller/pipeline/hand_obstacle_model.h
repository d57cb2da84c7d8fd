#pragma once
// The hand obstacle every method keeps clear of (obstacles.h HandObstacle), built from what the body
// tracker reports.
#include "controller/collision/obstacles.h"
#include "perception/hand_observation.h"

namespace handover {

// The hand obstacle (obstacles.h HandObstacle) from the tracked joints: a sphere on the palm centre and,
// where the tracker reports the joints, capsules from the palm centre to the middle fingertip and to the
// thumb tip, and from the wrist to the elbow. A radius of 0 leaves that part out.
struct HandModelConfig {
  double palm_radius = 0.07;     // m
  double finger_radius = 0.03;   // m around the palm-to-fingertip line: the fingers beside the middle one
  double thumb_radius = 0.025;   // m
  double forearm_radius = 0.045; // m: the forearm's 3 cm and the tracker's error
};

// Throws nothing: joints the observation lacks leave their capsules out.
HandObstacle handObstacle(const HandObservation& hand, const HandModelConfig& c);

}  // namespace handover
