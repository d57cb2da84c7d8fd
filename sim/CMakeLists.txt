# Meshes as solid objects: assimp import, checks and repairs, mass properties, convex hulls (qhull) and
# our convex decomposition.
add_library(handover_mesh mesh/triangle_mesh.cc mesh/mesh_repair.cc mesh/mass_properties.cc mesh/mesh_file.cc
  mesh/convex_hull.cc mesh/convex_decomposition.cc mesh/mesh_writers.cc mesh/example_meshes.cc)
target_include_directories(handover_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_mesh PUBLIC handover_common Eigen3::Eigen PRIVATE assimp::assimp Qhull::qhull_r)

# The scenario side without MuJoCo: scenarios, objects, the hand model, human motion, events, distances.
add_library(handover_scenario scenario/scenario.cc scenario/object_spec.cc scenario/hand_model.cc
  scenario/hand_keypoints.cc scenario/human_body.cc scenario/human_motion.cc scenario/approach_clearance.cc scenario/handover_events.cc scenario/holding_contact.cc scenario/shape_distance.cc
  scenario/mesh_object.cc scenario/example_objects.cc)
target_include_directories(handover_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_scenario PUBLIC handover_common handover_mesh)

# MJCF generation (text, no MuJoCo at run time): the scene, the Panda from its URDF, the human side.
add_library(handover_mjcf mjcf/mjcf_xml.cc mjcf/urdf_to_mjcf.cc mjcf/panda_hardware.cc mjcf/scene_builder.cc
  mjcf/handover_mjcf.cc)
target_link_libraries(handover_mjcf PUBLIC handover_scenario handover_kinematics PkgConfig::TINYXML2)

# The MuJoCo world: stepping, SimRobot, the off-screen camera, the scripted human, the monitor.
add_library(handover_sim mujoco/world.cc mujoco/contact_midphase.cc mujoco/sim_robot.cc mujoco/rgbd_camera.cc mujoco/osmesa_context.cc mujoco/ground_truth_masks.cc
  mujoco/handover_world.cc mujoco/handover_monitor.cc mujoco/scripted_human.cc mujoco/scene_obstacles.cc)
target_link_libraries(handover_sim PUBLIC handover_mjcf handover_robot handover_perception handover_mpc mujoco::mujoco
  PRIVATE PkgConfig::OSMESA)

# Simulated sensors: the body tracker.
add_library(handover_sensors sensors/skeleton_tracker.cc)
target_link_libraries(handover_sensors PUBLIC handover_sim handover_perception)

# Perception from simulator truth.
add_library(handover_oracle oracle/antipodal_grasps.cc oracle/mesh_grasps.cc oracle/open_gripper_clearance.cc oracle/oracle_perception.cc
  oracle/scenario_feasibility.cc)
target_link_libraries(handover_oracle PUBLIC handover_sim handover_perception handover_task)
