#pragma once
// What MJCF adds to the Panda converted from its URDF: joint servos, the gripper drive, the flange
// force/torque sensor, TCP site, finger-pad friction, motor armature and contact exclusions.
#include <tinyxml2.h>

#include <array>
#include <string>

#include "controller/common/types.h"
#include "controller/kinematics/joint_limits.h"

namespace handover {

struct PandaServoGains {
  // Joint-space PD gains (Nm/rad, Nm s/rad) that behave well in MuJoCo at 1 kHz.
  Vec7 kp = (Vec7() << 4500, 4500, 3500, 3500, 2000, 2000, 2000).finished();
  Vec7 kv = (Vec7() << 450, 450, 350, 350, 200, 200, 200).finished();
  double armature = 0.1;        // kg m^2, reflected motor inertia per arm joint
  double gripper_kp = 2000.0;   // N/m on the finger width
  // N s/m on the width, in the drive (Euler integrates it explicitly): the fingers closing together (0.03 kg)
  // see 4 kv, kv dt / m = 1.3 against the limit 2, slightly over-critical (critical: 7.7). As joint damping
  // (implicit) it made the pads chatter on a squeezed object: the constraint solver does not see the
  // damping, which at 0.2 N s per finger outweighs the finger's 15 g thirteen times within a step.
  double gripper_kv = 10.0;
  double finger_friction = 1.5;  // sliding friction of the finger pads
  double finger_solref_timeconst = 0.004;  // s, contact time constant of the pads (>= 2 timesteps)
};

// `doc` already holds the converted robot (appendUrdfRobot). A joint servo is an actuator of force
// ctrl - kp q and the joint's damping kv (the physics integrates damping implicitly, so Euler is stable
// with these gains at 1 kHz); SimRobot sets ctrl = kp q_d + kv dq_d + gravity and clamps the sum to the
// effort limit. The gripper drive is one actuator of force kp (ctrl - width) - kv d(width)/dt, clamped.
void addPandaHardware(tinyxml2::XMLDocument& doc, const JointLimits& limits,
                      const std::array<std::string, kDof>& joint_names, const PandaServoGains& gains);
// The hand's part of it alone (gripper drive, pad friction, F/T and TCP sites), for a hand without the arm.
void addPandaGripperHardware(tinyxml2::XMLDocument& doc, const PandaServoGains& gains);
// For scenes with a mesh object: mesh objects collide as convex pieces, and MuJoCo 2.2 makes one contact
// per convex pair, so a pad flat on a facet would hold the object at one wandering point. Against them
// (contype/conaffinity bit 2) each finger box becomes 2 x 3 tiles, one contact each; the whole box keeps
// every other contact (bit 1). Not added otherwise: scenes without one stay exactly as they were.
void addFingerContactTiles(tinyxml2::XMLDocument& doc, const PandaServoGains& gains);

}  // namespace handover
