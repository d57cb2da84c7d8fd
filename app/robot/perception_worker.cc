#include "app/robot/perception_worker.h"

#include <chrono>

namespace handover {
namespace {
constexpr auto kPoll = std::chrono::microseconds(200);  // see threaded_step_planner.cc
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }
}  // namespace

PerceptionWorker::PerceptionWorker(FrameSource& source, VisionStack& stack, bool lockstep)
    : source_(source), stack_(stack), lockstep_(lockstep) {
  thread_ = std::thread([this] { run(); });
}

PerceptionWorker::~PerceptionWorker() { stop(); }

void PerceptionWorker::stop() {
  stop_.store(true);
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

bool PerceptionWorker::requestSegmentation(double t, long take_tick, const HandObservation& hand, const FrameJoints& joints) {
  if (segment_.state.load(std::memory_order_acquire) != kIdle) return false;
  int into = 0;
  while (into == latest_ || into == grasps_from_) ++into;
  seg_into_ = into;
  seg_t_ = t;
  seg_hand_ = hand;
  seg_joints_ = joints;
  segment_.take_tick = take_tick;
  segment_.state.store(kRequested, std::memory_order_release);
  wake_.notify_one();
  return true;
}

bool PerceptionWorker::ready(Slot& slot, long k) {
  int s = slot.state.load(std::memory_order_acquire);
  if (s == kIdle || (lockstep_ && k < slot.take_tick)) return false;
  if (s == kRequested && lockstep_) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (slot.state.load(std::memory_order_acquire) == kRequested && !failed()) done_.wait_for(lock, kPoll);
    s = slot.state.load(std::memory_order_acquire);
  }
  return s == kDone;
}

bool PerceptionWorker::takeSegmentation(long k, bool& segmented) {
  if (!ready(segment_, k)) return false;
  segmented = seg_found_;
  if (seg_found_) latest_ = seg_into_;
  segment_.state.store(kIdle, std::memory_order_release);
  return true;
}

bool PerceptionWorker::requestGrasps(long take_tick) {
  if (latest_ < 0 || grasps_.state.load(std::memory_order_acquire) != kIdle) return false;
  grasps_from_ = latest_;
  latest_ = -1;
  grasps_.take_tick = take_tick;
  grasps_.state.store(kRequested, std::memory_order_release);
  wake_.notify_one();
  return true;
}

const std::vector<GraspCandidate>* PerceptionWorker::takeGrasps(long k) {
  if (!ready(grasps_, k)) return nullptr;
  grasps_.state.store(kIdle, std::memory_order_release);
  grasps_from_ = -1;
  return &grasp_result_;  // the worker writes it again only after the next request
}

void PerceptionWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_.load()) {
    const bool segment = segment_.state.load(std::memory_order_acquire) == kRequested;
    const bool grasps = grasps_.state.load(std::memory_order_acquire) == kRequested;
    if (!segment && !grasps) {
      wake_.wait_for(lock, kPoll);
      continue;
    }
    lock.unlock();
    try {
      work(segment, grasps);
    } catch (...) {
      error_ = std::current_exception();
      failed_.store(true, std::memory_order_release);
      return;  // its slots stay requested: nothing more is taken from it
    }
    done_.notify_one();
    lock.lock();
  }
}

void PerceptionWorker::work(bool segment, bool grasps) {
  if (segment) {
    const auto start = Clock::now();
    seg_found_ = source_.poll(seg_t_, frame_);
    if (seg_found_) {
      const FrameJoints joints = frame_.joints.value_or(seg_joints_);
      stack_.segment(frame_.frame, joints.q, joints.gripper_width, seg_hand_, segmented_[seg_into_]);
      ms_segmentation_.push_back(msSince(start));
    }
    segment_.state.store(kDone, std::memory_order_release);
  }
  if (grasps) {
    const auto start = Clock::now();
    grasp_result_ = stack_.grasps(segmented_[grasps_from_]);
    ms_grasps_.push_back(msSince(start));
    grasps_.state.store(kDone, std::memory_order_release);
  }
}

}  // namespace handover
