include(GoogleTest)

function(handover_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE HANDOVER_TEST_SCENES_DIR="${HANDOVER_DEFAULT_SCENES_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

handover_test(test_kinematics handover_sim)
handover_test(test_robot_interface handover_controller)
