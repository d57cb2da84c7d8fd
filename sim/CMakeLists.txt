add_library(handover_sim
  antipodal_grasps.cc
  oracle_perception.cc
  shape_distance.cc
  hand_model.cc
  handover_events.cc
  handover_mjcf.cc
  handover_monitor.cc
  handover_world.cc
  human_body.cc
  human_motion.cc
  object_spec.cc
  scenario.cc
  scripted_human.cc
  mjcf_xml.cc
  osmesa_context.cc
  panda_hardware.cc
  rgbd_camera.cc
  scene_obstacles.cc
  scene_builder.cc
  sim_robot.cc
  urdf_to_mjcf.cc
  world.cc
)
target_include_directories(handover_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(handover_sim PRIVATE HANDOVER_DEFAULT_SCENES_DIR="${HANDOVER_DEFAULT_SCENES_DIR}")
target_link_libraries(handover_sim
  PUBLIC handover_controller handover_perception handover_mpc handover_task mujoco::mujoco
  PRIVATE PkgConfig::TINYXML2 PkgConfig::OSMESA)
