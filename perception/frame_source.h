#pragma once
// Where the real-robot program's RGBD frames come from: a recording played back (frame_recording.h), or
// a live camera driver. Frames carry their capture time (the robot's clock), intrinsics and extrinsics.
#include <optional>

#include "perception/hand_observation.h"
#include "perception/rgbd_frame.h"

namespace handover {

// The robot's joints when a frame was taken: the vision stack masks the arm out with them.
struct FrameJoints {
  Vec7 q = Vec7::Zero();
  double gripper_width = 0;
};

struct CapturedFrame {
  RgbdFrame frame;
  // Known to a recording; a live source leaves it empty and the program looks the joints up by time.
  std::optional<FrameJoints> joints;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The newest frame taken at or before t (s, robot clock) that was not returned before, into `out`
  // (its buffers reused); false if there is none. Older frames not returned are skipped, as a camera
  // driver drops frames nobody read.
  virtual bool poll(double t, CapturedFrame& out) = 0;
  // No frame taken after t will come.
  virtual bool ended(double t) const = 0;
};

// Body tracking's outputs as they become available (a camera SDK's body tracker, or a recording of one).
class HandTrackSource {
 public:
  virtual ~HandTrackSource() = default;
  // The next output available by time t not returned before; false if there is none.
  virtual bool poll(double t, HandObservation& out) = 0;
};

}  // namespace handover
