# The `handover` command-line program.
add_library(handover_app cli_args.cc frame_files.cc cmd_config.cc cmd_perceive.cc cmd_fk.cc cmd_render.cc cmd_reach.cc cmd_feasibility.cc cmd_run.cc cmd_bench.cc cmd_sweep.cc cmd_video.cc cmd_reachability.cc cmd_contact_eval.cc cmd_example_object.cc cmd_robot.cc run_trainer.cc)
target_include_directories(handover_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_app PUBLIC handover_harness handover_sim handover_motion handover_frame_io
  nlohmann_json::nlohmann_json CLI11::CLI11)

# The real-robot program's loop: perception and the MPC in their own threads, the 1 kHz step, the watchdog.
add_library(handover_robot_program robot/perception_worker.cc robot/robot_session.cc robot/robot_episode_json.cc)
target_include_directories(handover_robot_program PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_robot_program PUBLIC handover_harness handover_pipeline handover_vision handover_frame_replay
  nlohmann_json::nlohmann_json)
target_link_libraries(handover_app PUBLIC handover_robot_program)
if(TARGET handover_franka)
  target_link_libraries(handover_app PUBLIC handover_franka)
endif()

add_executable(handover main.cc)
target_link_libraries(handover PRIVATE handover_app)

add_subdirectory(train)
