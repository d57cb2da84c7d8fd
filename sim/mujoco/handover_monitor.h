#pragma once
// Watches a handover world after every physics step: who touches the object, robot-human contact with
// its force, and the events of HandoverEventType. Reads only; the scripted human acts on what it sees.
#include <vector>

#include "sim/scenario/handover_events.h"
#include "sim/mujoco/world.h"

namespace handover {

struct ObjectContacts {
  bool left_finger = false, right_finger = false;  // the gripper's fingers
  bool robot_other = false;                        // any other robot link
  bool support = false;                            // table or floor
};

class HandoverMonitor {
 public:
  // `world` must hold the scenario's human and object (human_names.h) and the Panda, and outlive this.
  explicit HandoverMonitor(World& world);
  HandoverMonitor(const HandoverMonitor&) = delete;
  HandoverMonitor& operator=(const HandoverMonitor&) = delete;

  const std::vector<HandoverEvent>& events() const { return events_; }
  const std::vector<ContactEpisode>& contacts() const { return episodes_; }
  const ObjectContacts& objectContacts() const { return object_; }
  // How long both fingers have touched the object without a break, s (0 if they do not now).
  double bothFingersDuration() const { return both_fingers_for_; }
  bool robotTouchesObject() const { return object_.left_finger || object_.right_finger || object_.robot_other; }
  bool robotTouchesHuman() const { return touching_human_; }
  bool robotTouchesSupport() const { return touching_support_; }  // the table or the floor
  bool humanHolding() const;
  bool released() const { return released_; }
  bool dropped() const { return dropped_; }
  bool heldByRobot() const { return held_by_robot_; }
  const HandoverEvent* first(HandoverEventType type) const;

 private:
  enum class Role : unsigned char { kOther, kRobot, kLeftFinger, kRightFinger, kHuman, kObject, kSupport };
  void observe();
  void record(HandoverEventType type, const std::string& detail);

  World& world_;
  std::vector<Role> role_;  // per geom
  int weld_, object_dof_;
  ObjectContacts object_;
  bool touching_human_ = false, touching_support_ = false, released_ = false, dropped_ = false, held_by_robot_ = false;
  double both_fingers_for_ = 0, unsupported_free_for_ = 0, resting_free_for_ = 0;
  std::vector<HandoverEvent> events_;
  std::vector<ContactEpisode> episodes_;
};

}  // namespace handover
