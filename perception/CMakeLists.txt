# Runs on a real robot too: no MuJoCo here.
add_library(handover_perception point_cloud.cc gripper_geometry.cc)
target_include_directories(handover_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_perception PUBLIC handover_common)

# Frames to files: PNG images and H.264 video (OpenCV).
add_library(handover_frame_io io/image_io.cc io/video_writer.cc io/side_by_side_video.cc)
target_link_libraries(handover_frame_io PUBLIC handover_perception
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

# The vision stack: segmentation, clouds, grasps on clouds (runs on a real robot too).
add_library(handover_vision vision/cloud_filter.cc vision/cloud_grasp_sampler.cc vision/grasp_tracker.cc
  vision/hand_object_segmenter.cc vision/hand_region.cc vision/object_axes.cc vision/rigid_icp.cc vision/robot_body_model.cc vision/vision_stack.cc
  vision/voxel_index.cc)
target_link_libraries(handover_vision PUBLIC handover_perception handover_kinematics)

# Recorded frames: written by the simulator's episodes, played back into the real-robot program.
add_library(handover_frame_replay replay/frame_recording.cc)
target_link_libraries(handover_frame_replay PUBLIC handover_perception PRIVATE nlohmann_json::nlohmann_json)
