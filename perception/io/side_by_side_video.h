#pragma once
// Several episodes' films on one timeline, side by side (a grid of up to three columns): each panel
// titled with its method and captioned, frame by frame, with the task state and the time; a panel whose
// episode ended holds its last frame and shows the outcome. H.264 MP4 (video_writer.h).
#include <cstdint>
#include <string>
#include <vector>

#include "perception/rgbd_frame.h"

namespace handover {

struct PanelFrame {
  std::vector<uint8_t> jpeg;  // in memory as JPEG: an episode's ~750 frames take ~30 MB, not ~500
  double t_s = 0;
  std::string state;
};

// JPEG of the frame's colour image (quality 92).
PanelFrame encodePanelFrame(const RgbdFrame& frame, double t_s, const std::string& state);

struct Panel {
  std::string title;    // the method
  std::string outcome;  // shown once the film has ended, e.g. "success, approach 4.21 s"
  bool success = false;
  std::vector<PanelFrame> frames;
};

// Writes the panels (all of one size, width x height) to `path` at `fps`: as many frames as the longest
// film, then `hold_s` more with every panel ended (so the last one's outcome shows too). Returns the count. OutputError (write_file.h) if the file cannot be written; std::invalid_argument
// for no panels or a panel without frames.
int writeSideBySide(const std::vector<Panel>& panels, int width, int height, double fps, const std::string& path,
                    double hold_s = 1.5);

}  // namespace handover
