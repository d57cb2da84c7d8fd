# The `handover` command-line program.
add_library(handover_app cli_args.cc frame_files.cc cmd_config.cc cmd_perceive.cc cmd_fk.cc cmd_render.cc cmd_reach.cc cmd_feasibility.cc cmd_run.cc cmd_bench.cc cmd_sweep.cc cmd_video.cc cmd_reachability.cc cmd_contact_eval.cc cmd_example_object.cc run_trainer.cc)
target_include_directories(handover_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_app PUBLIC handover_harness handover_sim handover_motion handover_frame_io
  nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(handover main.cc)
target_link_libraries(handover PRIVATE handover_app)

add_subdirectory(train)
