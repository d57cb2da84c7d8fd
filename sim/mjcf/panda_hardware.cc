#include "sim/mjcf/panda_hardware.h"

#include <sstream>
#include <string>
#include <vector>

#include "controller/common/input_error.h"
#include "sim/mjcf/mjcf_xml.h"
#include "sim/mjcf/panda_names.h"
#include "sim/mjcf/urdf_to_mjcf.h"

namespace handover {
namespace {

tinyxml2::XMLElement* required(tinyxml2::XMLElement* root, const char* tag, const std::string& name) {
  tinyxml2::XMLElement* e = mjcf::findNamed(root, tag, name);
  if (!e) throw InputError("panda model", std::string(tag) + " '" + name + "'", "missing from the URDF");
  return e;
}

void exclude(tinyxml2::XMLElement* contact, const char* a, const char* b) {
  tinyxml2::XMLElement* e = contact->InsertNewChildElement("exclude");
  e->SetAttribute("body1", a);
  e->SetAttribute("body2", b);
}

// Finger pads: high friction with torsional friction, so a pinched object neither slides nor spins.
void padContact(tinyxml2::XMLElement* geom, const PandaServoGains& g) {
  geom->SetAttribute("friction", (mjcf::num(g.finger_friction) + " 0.02 0.0001").c_str());
  geom->SetAttribute("condim", 4);
  // Contact stiffness scales with the light fingers' mass: a short time constant keeps a 40 N grasp
  // from sinking millimetres into the object.
  geom->SetAttribute("solref", (mjcf::num(g.finger_solref_timeconst) + " 1").c_str());
  geom->SetAttribute("solimp", "0.95 0.99 0.001");
  geom->SetAttribute("priority", 1);  // the pads, not the object, set the contact parameters
}

}  // namespace

void addPandaHardware(tinyxml2::XMLDocument& doc, const JointLimits& limits,
                      const std::array<std::string, kDof>& joint_names, const PandaServoGains& g) {
  using namespace panda;
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  tinyxml2::XMLElement* actuators = mjcf::section(root, "actuator");
  const auto servos = servoActuators();
  for (int i = 0; i < kDof; ++i) {
    tinyxml2::XMLElement* joint = required(root, "joint", joint_names[i]);
    joint->SetAttribute("armature", mjcf::num(g.armature).c_str());
    // The servo's velocity gain joins the joint's damping: Euler integrates damping implicitly.
    joint->SetAttribute("damping", mjcf::num(joint->DoubleAttribute("damping") + g.kv[i]).c_str());
    tinyxml2::XMLElement* a = actuators->InsertNewChildElement("general");
    a->SetAttribute("name", servos[i]);
    a->SetAttribute("joint", joint_names[i].c_str());
    a->SetAttribute("gainprm", "1");
    a->SetAttribute("biastype", "affine");
    a->SetAttribute("biasprm", ("0 " + mjcf::num(-g.kp[i]) + " 0").c_str());
    // The effort limit bounds the servo's whole torque, damping included: SimRobot clamps it, so MuJoCo
    // keeps the range for reference only.
    a->SetAttribute("forcelimited", "false");
    a->SetAttribute("forcerange", (mjcf::num(-limits.tau_max[i]) + " " + mjcf::num(limits.tau_max[i])).c_str());
  }
  addPandaGripperHardware(doc, g);
}

void addPandaGripperHardware(tinyxml2::XMLDocument& doc, const PandaServoGains& g) {
  using namespace panda;
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  tinyxml2::XMLElement* actuators = mjcf::section(root, "actuator");
  // Gripper: one drive on the sum of the finger positions (the width); the URDF's mimic keeps them equal.
  tinyxml2::XMLElement* tendon = mjcf::section(root, "tendon")->InsertNewChildElement("fixed");
  tendon->SetAttribute("name", kWidthTendon);
  for (const char* j : {kFingerJoint1, kFingerJoint2}) {
    required(root, "joint", j);
    tinyxml2::XMLElement* e = tendon->InsertNewChildElement("joint");
    e->SetAttribute("joint", j);
    e->SetAttribute("coef", 1);
  }
  tinyxml2::XMLElement* grip = actuators->InsertNewChildElement("general");
  grip->SetAttribute("name", kGripperActuator);
  grip->SetAttribute("tendon", kWidthTendon);
  grip->SetAttribute("gainprm", mjcf::num(g.gripper_kp).c_str());
  grip->SetAttribute("biastype", "affine");
  grip->SetAttribute("biasprm", ("0 " + mjcf::num(-g.gripper_kp) + " " + mjcf::num(-g.gripper_kv)).c_str());
  grip->SetAttribute("forcerange", "-100 100");  // SimRobot narrows it to the commanded grasp force

  for (const char* finger : {kLeftFinger, kRightFinger}) {
    tinyxml2::XMLElement* body = required(root, "body", finger);
    for (auto* geom = body->FirstChildElement("geom"); geom; geom = geom->NextSiblingElement("geom"))
      if (geom->IntAttribute("group") == kCollisionGroup) padContact(geom, g);
  }

  tinyxml2::XMLElement* ft = required(root, "body", kHandBody)->InsertFirstChild(doc.NewElement("site"))->ToElement();
  ft->SetAttribute("name", kFtSite);
  ft->SetAttribute("size", "0.005");
  ft->SetAttribute("group", 4);
  tinyxml2::XMLElement* tcp = required(root, "body", kTcpBody)->InsertNewChildElement("site");
  tcp->SetAttribute("name", kTcpSite);
  tcp->SetAttribute("size", "0.005");
  tcp->SetAttribute("group", 4);

  tinyxml2::XMLElement* sensors = mjcf::section(root, "sensor");
  tinyxml2::XMLElement* f = sensors->InsertNewChildElement("force");
  f->SetAttribute("name", kForceSensor);
  f->SetAttribute("site", kFtSite);
  tinyxml2::XMLElement* t = sensors->InsertNewChildElement("torque");
  t->SetAttribute("name", kTorqueSensor);
  t->SetAttribute("site", kFtSite);

  // The closed fingers touch by design.
  exclude(mjcf::section(root, "contact"), kLeftFinger, kRightFinger);
}

void addFingerContactTiles(tinyxml2::XMLDocument& doc, const PandaServoGains& g) {
  using namespace panda;
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  for (const char* finger : {kLeftFinger, kRightFinger}) {
    tinyxml2::XMLElement* body = required(root, "body", finger);
    std::vector<tinyxml2::XMLElement*> boxes;
    for (auto* geom = body->FirstChildElement("geom"); geom; geom = geom->NextSiblingElement("geom"))
      if (geom->IntAttribute("group") == kCollisionGroup && std::string(geom->Attribute("type") ? geom->Attribute("type") : "") == "box")
        boxes.push_back(geom);
    for (tinyxml2::XMLElement* box : boxes) {
      if (!box->Attribute("size")) throw InputError("panda model", std::string(finger) + " collision box", "has no size");
      box->SetAttribute("conaffinity", 0);
      std::istringstream size_text(box->Attribute("size")), pos_text(box->Attribute("pos") ? box->Attribute("pos") : "0 0 0"),
          quat_text(box->Attribute("quat") ? box->Attribute("quat") : "1 0 0 0");
      Eigen::Vector3d half, pos;
      Eigen::Quaterniond q;
      size_text >> half.x() >> half.y() >> half.z();
      pos_text >> pos.x() >> pos.y() >> pos.z();
      quat_text >> q.w() >> q.x() >> q.y() >> q.z();
      q.normalize();
      int k = 0;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) {
          tinyxml2::XMLElement* tile = body->InsertNewChildElement("geom");
          tile->SetAttribute("name", (std::string(finger) + "_tile" + std::to_string(k++)).c_str());
          tile->SetAttribute("type", "box");
          tile->SetAttribute("group", kCollisionGroup);
          tile->SetAttribute("size", mjcf::vec({half.x() / 2, half.y(), half.z() / 3}).c_str());
          tile->SetAttribute("pos", mjcf::vec(pos + q * Eigen::Vector3d((i - 0.5) * half.x(), 0, (j - 1) * 2 * half.z() / 3)).c_str());
          tile->SetAttribute("quat", mjcf::quat(q).c_str());  // the box's own axes
          tile->SetAttribute("mass", 0);
          tile->SetAttribute("contype", 2);
          tile->SetAttribute("conaffinity", 2);
          padContact(tile, g);
        }
    }
  }
}

}  // namespace handover
