#include "sim/mjcf/scene_builder.h"

#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "controller/common/input_error.h"
#include "controller/kinematics/kinematic_chain.h"
#include "sim/mjcf/mjcf_xml.h"
#include "sim/mjcf/panda_names.h"
#include "sim/mjcf/urdf_to_mjcf.h"

namespace handover {
namespace {

void loadXmlFile(tinyxml2::XMLDocument& doc, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(path, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorStr());
}

void addCamera(tinyxml2::XMLElement* root, const CameraConfig& cam) {
  if (cam.width < 1 || cam.height < 1) throw InputError("camera", "width/height", "must be positive");
  if (!(cam.fovy_deg > 1 && cam.fovy_deg < 179)) throw InputError("camera", "fovy_deg", "must be in (1, 179)");
  tinyxml2::XMLElement* c = mjcf::section(root, "worldbody")->InsertNewChildElement("camera");
  c->SetAttribute("name", cam.name.c_str());
  c->SetAttribute("pos", mjcf::vec(cam.position).c_str());
  c->SetAttribute("xyaxes", lookAtXyAxes(cam.position, cam.target).c_str());
  c->SetAttribute("fovy", mjcf::num(cam.fovy_deg).c_str());
  // Off-screen buffers must hold the largest image rendered, else MuJoCo renders nothing.
  tinyxml2::XMLElement* global = mjcf::section(mjcf::section(root, "visual"), "global");
  global->SetAttribute("offwidth", std::max(cam.width, global->IntAttribute("offwidth", 640)));
  global->SetAttribute("offheight", std::max(cam.height, global->IntAttribute("offheight", 480)));
}

}  // namespace

std::string lookAtXyAxes(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  if ((target - position).norm() < 1e-9) throw InputError("camera", "target", "must not be the camera's position");
  const Eigen::Vector3d forward = (target - position).normalized();
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-6) throw InputError("camera", "target", "must not be straight above or below the camera");
  right.normalize();
  const Eigen::Vector3d up = right.cross(forward);
  return mjcf::vec(right) + " " + mjcf::vec(up);
}

std::string buildSceneMjcf(const SceneConfig& config) {
  const std::string dir = config.scenes_dir.empty() ? scenesDir() : config.scenes_dir;
  tinyxml2::XMLDocument doc;
  loadXmlFile(doc, dir + "/world/world.xml");
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  if (!root) throw InputError(dir + "/world/world.xml", "", "no <mujoco> root element");

  const UrdfModel urdf = loadUrdfFile(pandaUrdfPath(dir));
  const KinematicChain chain = KinematicChain::fromUrdf(urdf);
  if (config.floating_gripper) {
    // A free hand held by a stiff weld to a mocap target: moved by the target, with the physics of a
    // body that has mass and velocity (a mocap body itself would teleport).
    appendUrdfRobot(urdf, doc, panda::kHandBody);
    tinyxml2::XMLElement* hand = mjcf::findNamed(root, "body", panda::kHandBody);
    hand->InsertFirstChild(doc.NewElement("freejoint"))->ToElement()->SetAttribute("name", "gripper_free");
    tinyxml2::XMLElement* target = mjcf::section(root, "worldbody")->InsertNewChildElement("body");
    target->SetAttribute("name", panda::kGripperTarget);
    target->SetAttribute("mocap", "true");
    tinyxml2::XMLElement* weld = mjcf::section(root, "equality")->InsertNewChildElement("weld");
    weld->SetAttribute("name", panda::kGripperWeld);
    weld->SetAttribute("body1", panda::kGripperTarget);
    weld->SetAttribute("body2", panda::kHandBody);
    weld->SetAttribute("solref", "0.005 1");
    addPandaGripperHardware(doc, config.servo);
  } else {
    appendUrdfRobot(urdf, doc);
    addPandaHardware(doc, chain.limits(), chain.jointNames(), config.servo);
  }
  if (config.finger_tiles) addFingerContactTiles(doc, config.servo);
  addCamera(root, config.camera);

  for (size_t i = 0; i < config.extra_mjcf.size(); ++i) {
    const std::string name = "extra MJCF #" + std::to_string(i + 1);
    tinyxml2::XMLDocument fragment;
    const std::string& text = config.extra_mjcf[i];
    if (fragment.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      throw InputError(name, "line " + std::to_string(fragment.ErrorLineNum()), std::string("malformed XML: ") + fragment.ErrorStr());
    mjcf::merge(doc, fragment, name);
  }
  return mjcf::print(doc);
}

}  // namespace handover
