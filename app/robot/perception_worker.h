#pragma once
// The vision stack in its own thread, for the real-robot program: the 1 kHz loop asks for a frame's
// segmentation (9 Hz) and for grasps on the latest segmentation (5 Hz); the worker polls the frame source,
// runs the stack and leaves the result in the request's slot. The loop takes no lock and copies no image:
// a slot is owned by one thread at a time, as its atomic state says.
//
// Timing: with `lockstep` (a mock robot on recorded frames) a result is taken exactly `latency` after the
// request, the worker's compute time notwithstanding, as the simulator's episodes do; otherwise (a real
// robot) as soon as the worker has it.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "perception/frame_source.h"
#include "perception/vision/vision_stack.h"

namespace handover {

class PerceptionWorker {
 public:
  // `source` and `stack` are used by the worker thread only and must outlive it.
  PerceptionWorker(FrameSource& source, VisionStack& stack, bool lockstep);
  ~PerceptionWorker();
  PerceptionWorker(const PerceptionWorker&) = delete;
  PerceptionWorker& operator=(const PerceptionWorker&) = delete;

  // Loop thread. Segment the newest frame taken by t with this hand; `joints` stand in for a frame whose
  // source does not know them (the robot now). False if the last request is still running (skipped).
  bool requestSegmentation(double t, long take_tick, const HandObservation& hand, const FrameJoints& joints);
  // The segmentation's outcome once it may be taken at tick k: true and whether a frame was segmented.
  bool takeSegmentation(long k, bool& segmented);
  // Grasps on the latest segmentation taken (each feeds grasp generation once); false if there is none
  // or the last grasp request is still running.
  bool requestGrasps(long take_tick);
  // The grasps once they may be taken at tick k (valid until the next request).
  const std::vector<GraspCandidate>* takeGrasps(long k);

  // Ends the worker thread (after its current request); the loop must not request any more.
  void stop();
  // Wall-clock ms per call, by module; read after stop().
  const std::vector<double>& segmentationMs() const { return ms_segmentation_; }
  const std::vector<double>& graspMs() const { return ms_grasps_; }
  // A frame that could not be read or used (an InputError from the source): the worker stops working.
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  std::exception_ptr error() const { return failed() ? error_ : nullptr; }

 private:
  enum State : int { kIdle, kRequested, kDone };
  struct Slot {
    std::atomic<int> state{kIdle};
    long take_tick = 0;  // loop thread's
  };
  bool ready(Slot& slot, long k);
  void run();
  void work(bool segment, bool grasps);

  FrameSource& source_;
  VisionStack& stack_;
  const bool lockstep_;
  Slot segment_, grasps_;
  // Segmentation request and result (the slot's owner reads and writes them).
  double seg_t_ = 0;
  HandObservation seg_hand_;
  FrameJoints seg_joints_;
  bool seg_found_ = false;
  CapturedFrame frame_;
  // Segmentations: the worker writes one (seg_into_) while grasps may read another (grasps_from_); the
  // loop only picks the indices, so no buffer is touched by two threads at once.
  SegmentedFrame segmented_[3];
  int seg_into_ = 0, grasps_from_ = -1;
  int latest_ = -1;  // loop: the latest segmentation taken and not yet used for grasps
  std::vector<GraspCandidate> grasp_result_;
  std::vector<double> ms_segmentation_, ms_grasps_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
  std::mutex mutex_;  // the threads' sleeps only
  std::condition_variable wake_, done_;
  std::thread thread_;
};

}  // namespace handover
