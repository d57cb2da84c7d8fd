#pragma once
#include "perception/rgbd_frame.h"

namespace handover {

// Anything that delivers RGBD frames: the simulator's off-screen camera, or a real camera driver.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Fills `frame` (reusing its buffers); false if no frame could be produced.
  virtual bool capture(RgbdFrame& frame) = 0;
};

}  // namespace handover
