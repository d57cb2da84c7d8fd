add_library(handover_video cli/video_writer.cc)
target_include_directories(handover_video PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_video PUBLIC handover_perception PRIVATE opencv_core opencv_imgproc opencv_videoio)

# Episodes: the multi-rate loop, metrics, episode.json.
add_library(handover_episode episode/delayed_queue.h episode/episode_config.cc episode/episode_json.cc
  episode/episode_runner.cc episode/methods.cc episode/motion_metrics.cc episode/stats.cc episode/suite.cc)
target_include_directories(handover_episode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_episode PUBLIC handover_sim handover_task handover_video nlohmann_json::nlohmann_json)

add_library(handover_cli_lib cli/cli_args.cc cli/image_io.cc cli/cmd_fk.cc cli/cmd_render.cc
  cli/cmd_reach.cc cli/cmd_run.cc cli/cmd_bench.cc)
target_include_directories(handover_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_cli_lib PUBLIC handover_sim handover_mpc handover_episode handover_video nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

add_executable(handover cli/main.cc)
target_link_libraries(handover PRIVATE handover_cli_lib)

# Micro-benchmarks (Google Benchmark), built to build/bin/.
foreach(name bench_kinematics bench_physics bench_render bench_mpc)
  add_executable(${name} micro/${name}.cc)
  target_link_libraries(${name} PRIVATE handover_sim handover_mpc handover_task benchmark::benchmark benchmark::benchmark_main)
endforeach()
