# Runs on a real robot too: nothing under controller/ links MuJoCo. One library per folder, in
# dependency order.

# Types, strict YAML reading, input errors, SIMD lanes, where the data lives.
add_library(handover_common common/config_fields.cc common/scenes_dir.cc common/write_file.cc common/yaml_reader.cc)
target_include_directories(handover_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(handover_common PRIVATE HANDOVER_DEFAULT_SCENES_DIR="${HANDOVER_DEFAULT_SCENES_DIR}")
target_link_libraries(handover_common PUBLIC Eigen3::Eigen yaml-cpp)

# FK, Jacobians and IK from the URDF.
add_library(handover_kinematics kinematics/inverse_kinematics.cc kinematics/kinematic_chain.cc kinematics/urdf_model.cc)
target_link_libraries(handover_kinematics PUBLIC handover_common urdfdom::urdfdom_model PRIVATE PkgConfig::TINYXML2)

# The robot interface, its safety checks, the mock backend and limit-respecting command integration.
add_library(handover_robot robot/command_validator.cc robot/robot_hardware.cc robot/mock_robot.cc
  robot/acceleration_integrator.cc)
target_link_libraries(handover_robot PUBLIC handover_kinematics)

# The libfranka backend (a Panda through the FCI), only where libfranka is installed.
if(Franka_FOUND)
  add_library(handover_franka robot/franka/franka_robot.cc)
  target_link_libraries(handover_franka PUBLIC handover_robot Franka::Franka)
  target_compile_definitions(handover_franka PUBLIC HANDOVER_HAVE_FRANKA)
endif()

# The robot as link spheres.
add_library(handover_collision collision/collision_model.cc)
target_link_libraries(handover_collision PUBLIC handover_kinematics)

# The sampling-based MPC.
add_library(handover_mpc mpc/mpc_controller.cc mpc/step_planner.cc mpc/threaded_step_planner.cc mpc/cost_factory.cc mpc/mpc_config.cc mpc/mpc_goals.cc mpc/mppi.cc
  mpc/rollout_kinematics.cc mpc/worker_pool.cc)
target_link_libraries(handover_mpc PUBLIC handover_collision handover_robot)
# The rollout's lanes: -fno-math-errno lets sqrt vectorise; SIMD code is checked against the double reference.
target_compile_options(handover_mpc PRIVATE -fno-math-errno)

# Task layer: state machine, grasp selection, reachability.
add_library(handover_task task/grasp_feasibility.cc task/grasp_selector.cc task/ik_reachability.cc task/task_state_machine.cc)
target_link_libraries(handover_task PUBLIC handover_collision handover_robot handover_perception)

# Learned models, run by the project's own code (trained by app/train with libtorch).
add_library(handover_learned learned/mlp.cc learned/mlp_lanes.cc learned/pose_features.cc learned/learned_reachability.cc
  learned/model_file.cc learned/contact_window.cc learned/temporal_conv_net.cc learned/learned_contact.cc)
target_link_libraries(handover_learned PUBLIC handover_task handover_common)

# Motion policies: the MPC's, the reactive baseline, the line proposal.
add_library(handover_motion motion/branch_guide.cc motion/line_proposal.cc motion/rmpflow_policy.cc motion/mpc_policy.cc motion/reactive_policy.cc)
target_link_libraries(handover_motion PUBLIC handover_mpc handover_task)

# The handover pipeline: methods and the wiring of task, selection and motion.
add_library(handover_pipeline pipeline/handover_pipeline.cc pipeline/hand_obstacle_model.cc pipeline/methods.cc pipeline/motion_stack.cc pipeline/pipeline_config.cc pipeline/speed_scale.cc)
target_link_libraries(handover_pipeline PUBLIC handover_motion handover_task handover_learned)
