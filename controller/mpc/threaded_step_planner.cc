#include "controller/mpc/threaded_step_planner.h"

#include <chrono>

namespace handover {
namespace {
// Backstop of the sleeps: a wake-up sent between a thread's check and its wait is lost (the loop notifies
// without the mutex), so no thread sleeps longer than this before it looks again.
constexpr auto kPoll = std::chrono::microseconds(200);
}  // namespace

ThreadedStepPlanner::ThreadedStepPlanner(Mppi& mppi, Proposer proposer, bool lockstep)
    : mppi_(mppi), proposer_(std::move(proposer)), lockstep_(lockstep) {
  request_.goals.tcp_goals.reserve(PreparedGoals<float>::kMaxGoals);
  thread_ = std::thread([this] { run(); });
}

ThreadedStepPlanner::~ThreadedStepPlanner() {
  stop_.store(true);
  requested_.notify_one();
  thread_.join();
}

void ThreadedStepPlanner::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_.load()) {
    if (state_.load(std::memory_order_acquire) != kRequested) {
      requested_.wait_for(lock, kPoll);
      continue;
    }
    lock.unlock();
    try {
      if (request_.reset) mppi_.reset();
      result_ = optimiseStep(mppi_, proposer_, request_.q, request_.dq, request_.goals);
    } catch (const std::exception& e) {
      error_ = e.what();
      failed_.store(true, std::memory_order_release);
      return;  // every plan from now on is late: the watchdog stops the robot
    }
    iterations_.fetch_add(mppi_.config().iterations_per_step, std::memory_order_relaxed);
    state_.store(kDone, std::memory_order_release);
    done_.notify_one();
    lock.lock();
  }
}

void ThreadedStepPlanner::waitDone() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (state_.load(std::memory_order_acquire) == kRequested && !failed()) done_.wait_for(lock, kPoll);
}

void ThreadedStepPlanner::reset() {
  reset_pending_ = true;
  if (state_.load(std::memory_order_acquire) != kIdle) discard_result_ = true;
}

PlanStatus ThreadedStepPlanner::plan(const Vec7&, const Vec7&, const MpcGoals&, Vec7& target) {
  if (failed()) return PlanStatus::kLate;
  int s = state_.load(std::memory_order_acquire);
  if (s == kRequested && lockstep_) {
    waitDone();
    if (failed()) return PlanStatus::kLate;
    s = kDone;
  }
  if (s == kIdle) return PlanStatus::kNone;
  // Still on a request: late, also when that request belonged to the motion before reset().
  if (s == kRequested) return PlanStatus::kLate;
  const bool stale = discard_result_;
  discard_result_ = false;
  if (!stale) target = result_;
  state_.store(kIdle, std::memory_order_release);
  return stale ? PlanStatus::kNone : PlanStatus::kReady;
}

void ThreadedStepPlanner::prepare(const Vec7& q, const Vec7& dq, const MpcGoals& goals) {
  if (state_.load(std::memory_order_acquire) != kIdle) return;  // still on a late plan: it is taken next step
  request_.q = q;
  request_.dq = dq;
  request_.goals.tcp_goals.assign(goals.tcp_goals.begin(), goals.tcp_goals.end());  // within the reserved room
  request_.goals.q_goal = goals.q_goal;
  request_.goals.hand = goals.hand;
  request_.goals.camera = goals.camera;
  request_.goals.table = goals.table;
  request_.goals.held_radius = goals.held_radius;
  request_.reset = reset_pending_;
  reset_pending_ = false;
  state_.store(kRequested, std::memory_order_release);
  requested_.notify_one();
}

}  // namespace handover
