#pragma once
// H.264 MP4 from RGB frames (OpenCV's FFmpeg backend).
#include <memory>
#include <string>

#include "perception/rgbd_frame.h"

namespace handover {

class VideoWriter {
 public:
  // Throws std::runtime_error if the file cannot be opened for writing.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  void write(const RgbdFrame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handover
