#pragma once
// Composes the simulated world as MJCF text: scenes/world/world.xml, the Panda converted from
// scenes/panda/panda.urdf with its hardware (joint servos, gripper, F/T sensor), the RGBD camera and
// any extra MJCF fragments (objects, the human, test fixtures).
#include <string>
#include <vector>

#include "controller/common/scenes_dir.h"
#include "controller/common/types.h"
#include "sim/mjcf/panda_hardware.h"

namespace handover {

// Like the paper's Azure Kinect: 1280x720 colour, about 90 x 59 degrees field of view.
struct CameraConfig {
  std::string name = "rgbd";
  Eigen::Vector3d position{0.10, -1.10, 0.90};  // base frame, m: beside the robot, on its right
  Eigen::Vector3d target{0.60, 0.00, 0.25};     // looks at the handover zone in front of the robot
  int width = 1280;
  int height = 720;
  double fovy_deg = 59.0;
};

struct SceneConfig {
  std::string scenes_dir;  // defaults to scenesDir()
  CameraConfig camera;
  PandaServoGains servo;
  // The Panda's hand alone as a mocap body (grasp trials), instead of the arm on the table.
  bool floating_gripper = false;
  bool finger_tiles = false;  // the finger pads' contact tiles for mesh objects (addFingerContactTiles)
  std::vector<std::string> extra_mjcf;  // fragments with a <mujoco> root, merged into the scene
};

std::string buildSceneMjcf(const SceneConfig& config);

// Camera orientation as MJCF xyaxes: looks from `position` at `target` with the image's up toward +z.
std::string lookAtXyAxes(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

}  // namespace handover
