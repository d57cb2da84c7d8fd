#pragma once
// H.264 MP4 from RGB frames (OpenCV's FFmpeg backend), written to a temporary file beside the target
// and renamed into place by finish(): an interrupted recording leaves the previous file as it was.
#include <memory>
#include <string>

#include "perception/rgbd_frame.h"

namespace handover {

class VideoWriter {
 public:
  // Throws OutputError (write_file.h) if the file cannot be opened for writing.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // without finish(): the temporary file is removed
  void write(const RgbdFrame& frame);
  // Closes the stream and renames it into place; OutputError if nothing usable was written.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handover
