# Runs on a real robot too: no MuJoCo here.
add_library(handover_perception point_cloud.cc)
target_include_directories(handover_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_perception PUBLIC handover_common)

# Frames to files: PNG images and H.264 video (OpenCV).
add_library(handover_frame_io io/image_io.cc io/video_writer.cc)
target_link_libraries(handover_frame_io PUBLIC handover_perception
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
