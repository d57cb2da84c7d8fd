#pragma once
// A fixed set of threads that run one job together and return: the MPC splits its particle blocks over
// them each iteration. The caller's thread is worker 0, so a pool of one starts no thread. run() allocates
// nothing; the job is called with each worker's index and must not throw. Waiting threads spin for a short
// while before they sleep: waking a sleeping thread costs tens of microseconds in a virtual machine, a
// tenth of an iteration.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace handover {

class WorkerPool {
 public:
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }
  // Calls job(w) for every worker w in [0, size()) at once; returns when all have returned.
  template <typename Job>
  void run(Job& job) {
    runErased(&job, [](void* j, int w) { (*static_cast<Job*>(j))(w); });
  }

 private:
  void runErased(void* job, void (*call)(void*, int));
  void loop(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  void* job_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace handover
