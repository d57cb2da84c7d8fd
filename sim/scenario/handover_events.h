#pragma once
// What happened during a handover, with simulated time: the events a benchmark scores.
#include <set>
#include <string>
#include <vector>

namespace handover {

enum class HandoverEventType {
  kRobotHumanContact,  // a robot link touched the human's hand or forearm (start of a contact episode)
  kHumanReleased,      // the human let go of the object
  kObjectHeldByRobot,  // released, both fingers on the object, nothing else supports it
  kObjectDropped,      // released and held by no one: falling, or come to rest on the table or floor
};

const char* eventName(HandoverEventType type);

struct HandoverEvent {
  double time = 0;
  HandoverEventType type = HandoverEventType::kHumanReleased;
  std::string detail;
};

// One stretch of uninterrupted robot-human contact.
struct ContactEpisode {
  double start = 0, end = 0;
  std::set<std::string> robot_bodies, human_geoms;
  double peak_force_n = 0;  // largest total normal force in one step
};

}  // namespace handover
