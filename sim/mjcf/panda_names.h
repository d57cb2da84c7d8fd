#pragma once
// Names shared by the Panda's MJCF (panda_hardware.cc) and its driver (sim_robot.cc).
#include <array>

namespace handover::panda {

constexpr const char* kHandBody = "panda_hand";
constexpr const char* kTcpBody = "panda_hand_tcp";
constexpr const char* kLeftFinger = "panda_leftfinger";
constexpr const char* kRightFinger = "panda_rightfinger";
constexpr const char* kFingerJoint1 = "panda_finger_joint1";
constexpr const char* kFingerJoint2 = "panda_finger_joint2";
constexpr const char* kFtSite = "ft_sensor";   // at the flange, in the hand body (flange frame rotated -45 deg)
constexpr const char* kTcpSite = "tcp";
constexpr const char* kForceSensor = "ft_force";
constexpr const char* kTorqueSensor = "ft_torque";
constexpr const char* kWidthTendon = "finger_width";
constexpr const char* kGripperActuator = "gripper";
constexpr const char* kGripperTarget = "gripper_target";  // floating gripper: the mocap body it follows
constexpr const char* kGripperWeld = "gripper_hold";
inline std::array<const char*, 7> servoActuators() {
  return {"servo1", "servo2", "servo3", "servo4", "servo5", "servo6", "servo7"};
}

}  // namespace handover::panda
