# Runs on a real robot too: no MuJoCo here.
add_library(handover_controller
  kinematics/inverse_kinematics.cc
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

add_library(handover_mpc
  common/yaml_reader.cc
  mpc/acceleration_integrator.cc
  mpc/collision_model.cc
  mpc/mpc_controller.cc
  mpc/cost_factory.cc
  mpc/mpc_config.cc
  mpc/mpc_goals.cc
  mpc/mppi.cc
  mpc/rollout_kinematics.cc
  mpc/worker_pool.cc
)
target_include_directories(handover_mpc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_mpc PUBLIC handover_controller yaml-cpp)
# The rollout's lanes: -fno-math-errno lets sqrt vectorise; SIMD code is checked against the double reference.
target_compile_options(handover_mpc PRIVATE -fno-math-errno)

# The task layer and the baseline: state machine, grasp selection, reachability, motion policies.
add_library(handover_task
  baseline/reactive_policy.cc
  task/grasp_selector.cc
  task/ik_reachability.cc
  task/line_proposal.cc
  task/mpc_policy.cc
  task/task_state_machine.cc
)
target_include_directories(handover_task PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_task PUBLIC handover_mpc)
