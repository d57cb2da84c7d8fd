# The program's version and commit, regenerated at every build (rewritten only when they change).
set(HANDOVER_VERSION_CC ${CMAKE_BINARY_DIR}/generated/program_version.cc)
add_custom_target(handover_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${HANDOVER_VERSION_CC} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${HANDOVER_VERSION_CC})
add_library(handover_version STATIC ${HANDOVER_VERSION_CC})
add_dependencies(handover_version handover_version_file)
target_include_directories(handover_version PUBLIC ${PROJECT_SOURCE_DIR})

# The harness: episodes (the multi-rate loop, metrics, episode.json) and suites.
add_library(handover_harness harness/episode_config.cc harness/episode_json.cc harness/episode_perception.cc harness/grasp_trial.cc harness/perceive.cc harness/perception_suite.cc harness/stored_result.cc harness/yardstick_scene.cc harness/suite_estimate.cc
  harness/episode_runner.cc harness/feasibility.cc
  harness/motion_metrics.cc harness/progress_line.cc harness/stats.cc harness/bootstrap.cc harness/suite.cc harness/sweep_spec.cc harness/sweep.cc harness/handoversim_summary.cc harness/reachability_dataset.cc harness/rank_metrics.cc harness/contact_dataset.cc harness/contact_metrics.cc harness/contact_evaluation.cc)
target_include_directories(handover_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_harness PUBLIC handover_version handover_learned handover_oracle handover_sensors handover_vision handover_sim handover_pipeline handover_frame_io handover_frame_replay
  nlohmann_json::nlohmann_json)

# The yardstick (BM_RobotScenePhysicsStep) and the report of every benchmark in its units.
add_library(handover_yardstick micro/yardstick.cc)
target_link_libraries(handover_yardstick PUBLIC handover_harness benchmark::benchmark)

# Micro-benchmarks (Google Benchmark), built to build/bin/; each runs the yardstick and reports ratios.
foreach(name bench_kinematics bench_physics bench_render bench_mpc)
  add_executable(${name} micro/${name}.cc)
  target_link_libraries(${name} PRIVATE handover_sim handover_mpc handover_motion handover_yardstick)
endforeach()
foreach(name bench_perception bench_episode bench_reachability bench_mesh)
  add_executable(${name} micro/${name}.cc)
  target_link_libraries(${name} PRIVATE handover_harness handover_yardstick)
endforeach()
