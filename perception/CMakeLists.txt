# Runs on a real robot too: no MuJoCo here.
add_library(handover_perception point_cloud.cc)
target_include_directories(handover_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_perception PUBLIC handover_controller Eigen3::Eigen)
