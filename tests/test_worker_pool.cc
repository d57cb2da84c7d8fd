// WorkerPool: every worker index runs once per run(), all together, and run() returns after all of them.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>
#include <vector>

#include "controller/mpc/worker_pool.h"

namespace handover {
namespace {

TEST(WorkerPool, RunsEveryWorkerIndexOncePerRun) {
  for (int size : {1, 2, 3}) {
    WorkerPool pool(size);
    ASSERT_EQ(pool.size(), size);
    std::vector<std::atomic<int>> calls(size);
    auto job = [&](int w) { calls[w].fetch_add(1); };
    for (int run = 0; run < 200; ++run) pool.run(job);
    for (int w = 0; w < size; ++w) EXPECT_EQ(calls[w].load(), 200) << "worker " << w << " of " << size;
  }
}

TEST(WorkerPool, WorkerZeroIsTheCallersThreadAndTheOthersAreDistinct) {
  WorkerPool pool(3);
  std::vector<std::thread::id> ids(3);
  auto job = [&](int w) { ids[w] = std::this_thread::get_id(); };
  pool.run(job);
  EXPECT_EQ(ids[0], std::this_thread::get_id());
  EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), 3u);
}

TEST(WorkerPool, RunReturnsOnlyAfterEveryWorkerFinished) {
  WorkerPool pool(2);
  std::atomic<int> finished{0};
  auto job = [&](int w) {
    if (w == 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the slow one is not the caller
    finished.fetch_add(1);
  };
  for (int run = 1; run <= 5; ++run) {
    pool.run(job);
    EXPECT_EQ(finished.load(), 2 * run);
  }
}

TEST(WorkerPool, SplitsWorkLikeTheMpcDoesWithTheSameSum) {
  // Blocks dealt out by index stride, as the MPC deals its particle blocks: the sum cannot depend on
  // the pool's size.
  constexpr int kBlocks = 37;
  auto total = [](int size) {
    WorkerPool pool(size);
    std::vector<double> partial(size, 0.0);
    auto job = [&](int w) {
      for (int b = w; b < kBlocks; b += size) partial[w] += b * 0.5;
    };
    pool.run(job);
    double sum = 0;
    for (double p : partial) sum += p;
    return sum;
  };
  EXPECT_EQ(total(1), total(2));
  EXPECT_EQ(total(1), total(3));
  EXPECT_EQ(total(1), 0.5 * kBlocks * (kBlocks - 1) / 2);
}

}  // namespace
}  // namespace handover
