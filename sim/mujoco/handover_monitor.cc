#include "sim/mujoco/handover_monitor.h"

#include <algorithm>
#include <cstring>

#include "sim/mjcf/human_names.h"
#include "sim/mjcf/panda_names.h"

namespace handover {
namespace {

// An object released and untouched by the robot counts as dropped once it falls this fast, or once it
// has lain on a support this long.
constexpr double kFallingSpeed = 0.3;   // m/s downward
constexpr double kFallingTime = 0.05;   // s
constexpr double kRestingTime = 0.1;    // s

}  // namespace

HandoverMonitor::HandoverMonitor(World& world)
    : world_(world),
      weld_(world.id(mjOBJ_EQUALITY, human::kGripWeld)),
      object_dof_(world.model()->jnt_dofadr[world.id(mjOBJ_JOINT, human::kObjectJoint)]) {
  const mjModel* m = world.model();
  const int hand = world.id(mjOBJ_BODY, human::kHandBody), object = world.id(mjOBJ_BODY, human::kObjectBody);
  const int table = world.id(mjOBJ_BODY, human::kTableBody), floor = world.id(mjOBJ_GEOM, human::kFloorGeom);
  const int left = world.id(mjOBJ_BODY, panda::kLeftFinger), right = world.id(mjOBJ_BODY, panda::kRightFinger);
  role_.assign(m->ngeom, Role::kOther);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (b == left) role_[g] = Role::kLeftFinger;
    else if (b == right) role_[g] = Role::kRightFinger;
    else if (name && std::strncmp(name, "panda_", 6) == 0) role_[g] = Role::kRobot;
    else if (b == hand) role_[g] = Role::kHuman;
    else if (b == object) role_[g] = Role::kObject;
    else if (b == table || g == floor) role_[g] = Role::kSupport;
  }
  world.addObserver([this] { observe(); });
}

bool HandoverMonitor::humanHolding() const { return world_.model()->eq_active[weld_] != 0; }

const HandoverEvent* HandoverMonitor::first(HandoverEventType type) const {
  for (const HandoverEvent& e : events_)
    if (e.type == type) return &e;
  return nullptr;
}

void HandoverMonitor::record(HandoverEventType type, const std::string& detail) {
  events_.push_back({world_.time(), type, detail});
}

void HandoverMonitor::observe() {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  const double dt = m->opt.timestep;
  object_ = {};
  bool human_contact = false, support_contact = false;
  double human_force = 0;
  std::set<std::string> robot_bodies, human_geoms;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    Role a = role_[c.geom1], b = role_[c.geom2];
    int ga = c.geom1, gb = c.geom2;
    if (a > b) {
      std::swap(a, b);
      std::swap(ga, gb);
    }
    const bool a_robot = a == Role::kRobot || a == Role::kLeftFinger || a == Role::kRightFinger;
    if (b == Role::kObject) {
      if (a == Role::kLeftFinger) object_.left_finger = true;
      else if (a == Role::kRightFinger) object_.right_finger = true;
      else if (a == Role::kRobot) object_.robot_other = true;
    } else if (a == Role::kObject && b == Role::kSupport) {
      object_.support = true;
    } else if (a_robot && b == Role::kSupport) {
      support_contact = true;
    } else if (a_robot && b == Role::kHuman) {
      human_contact = true;
      mjtNum f[6];
      mj_contactForce(m, d, i, f);
      human_force += std::abs(f[0]);
      robot_bodies.insert(mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[ga]));
      const char* g = mj_id2name(m, mjOBJ_GEOM, gb);
      human_geoms.insert(g ? g : "?");
    }
  }

  if (human_contact) {
    if (!touching_human_) {
      std::string links;
      for (const std::string& n : robot_bodies) links += (links.empty() ? "" : ",") + n;
      record(HandoverEventType::kRobotHumanContact, links);
      episodes_.push_back({world_.time(), world_.time(), {}, {}, 0});
    }
    ContactEpisode& e = episodes_.back();
    e.end = world_.time();
    e.robot_bodies.insert(robot_bodies.begin(), robot_bodies.end());
    e.human_geoms.insert(human_geoms.begin(), human_geoms.end());
    e.peak_force_n = std::max(e.peak_force_n, human_force);
  }
  touching_human_ = human_contact;
  touching_support_ = support_contact;

  both_fingers_for_ = object_.left_finger && object_.right_finger ? both_fingers_for_ + dt : 0;

  if (!released_ && !humanHolding()) {
    released_ = true;
    record(HandoverEventType::kHumanReleased, "");
  }
  if (!released_) return;
  const bool fingers = object_.left_finger && object_.right_finger;
  if (!held_by_robot_ && fingers && !object_.support) {
    held_by_robot_ = true;
    record(HandoverEventType::kObjectHeldByRobot, "");
  }
  if (dropped_) return;
  const bool free = !robotTouchesObject();
  const double vz = d->qvel[object_dof_ + 2];
  unsupported_free_for_ = free && !object_.support && vz < -kFallingSpeed ? unsupported_free_for_ + dt : 0;
  resting_free_for_ = free && object_.support ? resting_free_for_ + dt : 0;
  if (unsupported_free_for_ >= kFallingTime || resting_free_for_ >= kRestingTime) {
    dropped_ = true;
    record(HandoverEventType::kObjectDropped, resting_free_for_ > 0 ? "on a support" : "falling");
  }
}

}  // namespace handover
