#include "controller/mpc/worker_pool.h"

#include <chrono>
#include <stdexcept>

namespace handover {
namespace {

// Spins until `ready()` or about `limit` has passed; returns ready().
template <typename Ready>
bool spinFor(const Ready& ready, std::chrono::microseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    if ((i & 63) == 63 && std::chrono::steady_clock::now() > until) return ready();
#if defined(__SSE2__)
    __builtin_ia32_pause();
#endif
  }
}

constexpr std::chrono::microseconds kSpin{200};

}  // namespace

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
  if (threads_.empty()) return call(job, 0);
  job_ = job;
  call_ = call;
  pending_.store(static_cast<int>(threads_.size()), std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);  // a worker about to sleep sees the new generation or the notify
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  call(job, 0);
  auto done = [this] { return pending_.load(std::memory_order_acquire) == 0; };
  if (spinFor(done, kSpin)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, done);
}

void WorkerPool::loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    auto started = [&] { return stop_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen; };
    if (!spinFor(started, kSpin)) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, started);
    }
    if (stop_.load(std::memory_order_acquire)) return;
    seen = generation_.load(std::memory_order_acquire);
    call_(job_, worker);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace handover
