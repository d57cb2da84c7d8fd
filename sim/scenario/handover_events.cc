#include "sim/scenario/handover_events.h"

namespace handover {

const char* eventName(HandoverEventType type) {
  switch (type) {
    case HandoverEventType::kRobotHumanContact: return "robot_human_contact";
    case HandoverEventType::kHumanReleased: return "human_released";
    case HandoverEventType::kObjectHeldByRobot: return "object_held_by_robot";
    case HandoverEventType::kObjectDropped: return "object_dropped";
  }
  return "unknown";
}

}  // namespace handover
