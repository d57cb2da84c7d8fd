#pragma once
// The MPC in its own thread, for a robot whose 1 kHz loop must never wait for it (libfranka's control
// callback). At a step's start the loop takes the plan finished for it and asks for the next step's, from
// the state its commands will have reached by then; the optimisation runs meanwhile.
//
// The handover is one request slot and one result slot, owned in turn as an atomic state says: the loop
// thread takes no lock and allocates nothing (the goal set is copied into reserved room). A step whose plan
// is not finished brakes and counts as late (the watchdog's count); the plan finished a step late is used
// at the next step (planned from the state predicted a step earlier). With `lockstep`, plan() waits for
// the plan instead of reporting it late: a mock robot's episode then does not depend on how fast the
// machine is.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "controller/mpc/step_planner.h"

namespace handover {

class ThreadedStepPlanner final : public StepPlanner {
 public:
  ThreadedStepPlanner(Mppi& mppi, Proposer proposer, bool lockstep);
  ~ThreadedStepPlanner() override;
  ThreadedStepPlanner(const ThreadedStepPlanner&) = delete;
  ThreadedStepPlanner& operator=(const ThreadedStepPlanner&) = delete;

  void reset() override;
  PlanStatus plan(const Vec7& q, const Vec7& dq, const MpcGoals& goals, Vec7& target) override;
  void prepare(const Vec7& q, const Vec7& dq, const MpcGoals& goals) override;
  bool pipelined() const override { return true; }
  int iterations() const override { return iterations_.load(std::memory_order_relaxed); }
  // The optimisation threw (its message in error()): every plan is late from then on.
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  const std::string& error() const { return error_; }  // once failed()

 private:
  enum State : int { kIdle, kRequested, kDone };
  struct Request {
    Vec7 q = Vec7::Zero(), dq = Vec7::Zero();
    MpcGoals goals;
    bool reset = false;
  };
  void run();
  void waitDone();

  Mppi& mppi_;
  Proposer proposer_;
  const bool lockstep_;
  Request request_;  // written by the loop in kIdle, read by the planner in kRequested
  Vec7 result_ = Vec7::Zero();  // written by the planner in kRequested, read by the loop in kDone
  std::atomic<int> state_{kIdle};
  std::atomic<bool> stop_{false};
  std::atomic<int> iterations_{0};
  std::atomic<bool> failed_{false};
  std::string error_;
  bool reset_pending_ = false;   // loop thread: the next request starts a fresh plan
  bool discard_result_ = false;  // loop thread: the request in flight belongs to the motion before reset()
  std::mutex mutex_;             // only for the threads' sleeps, never taken by the loop in real time
  std::condition_variable requested_, done_;
  std::thread thread_;
};

}  // namespace handover
