# Runs on a real robot too: no MuJoCo here.
add_library(handover_controller
  kinematics/kinematic_chain.cc
  kinematics/urdf_model.cc
  robot/command_validator.cc
  robot/robot_hardware.cc
  robot/mock_robot.cc
)
target_include_directories(handover_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_controller
  PUBLIC Eigen3::Eigen urdfdom::urdfdom_model
  PRIVATE PkgConfig::TINYXML2)
