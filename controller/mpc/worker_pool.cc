#include "controller/mpc/worker_pool.h"

#include <stdexcept>

namespace handover {

WorkerPool::WorkerPool(int workers) {
  if (workers < 1) throw std::invalid_argument("WorkerPool: at least one worker");
  for (int w = 1; w < workers; ++w) threads_.emplace_back([this, w] { loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::runErased(void* job, void (*call)(void*, int)) {
  if (!threads_.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    call_ = call;
    pending_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  start_.notify_all();
  call(job, 0);
  if (threads_.empty()) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void WorkerPool::loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    void* job;
    void (*call)(void*, int);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      call = call_;
    }
    call(job, worker);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace handover
