// DelayedQueue: a module's output becomes visible at its ready tick, in order, never before.
#include <gtest/gtest.h>

#include <string>

#include "benchmarks/harness/delayed_queue.h"

namespace handover {
namespace {

TEST(DelayedQueue, NothingIsVisibleBeforeItsReadyTick) {
  DelayedQueue<int> q;
  q.push(150, 7);
  int out = 0;
  for (long tick = 0; tick < 150; ++tick) ASSERT_FALSE(q.pop(tick, out)) << tick;
  ASSERT_TRUE(q.pop(150, out));
  EXPECT_EQ(out, 7);
  EXPECT_FALSE(q.pop(151, out));
}

TEST(DelayedQueue, OutputsComeOutInOrderAndAllThatAreReadyAtOnce) {
  DelayedQueue<std::string> q;
  q.push(50, "a");
  q.push(117, "b");
  q.push(184, "c");
  std::string out;
  EXPECT_FALSE(q.pop(49, out));
  ASSERT_TRUE(q.pop(200, out));  // a late caller gets every ready output, oldest first
  EXPECT_EQ(out, "a");
  ASSERT_TRUE(q.pop(200, out));
  EXPECT_EQ(out, "b");
  ASSERT_TRUE(q.pop(200, out));
  EXPECT_EQ(out, "c");
  EXPECT_FALSE(q.pop(200, out));
}

TEST(DelayedQueue, AnOutputThatIsNotReadyHoldsBackTheOnesBehindIt) {
  // Latencies are per module and constant: outputs are pushed in ready order. One pushed out of order
  // waits behind the earlier one rather than overtaking it.
  DelayedQueue<int> q;
  q.push(100, 1);
  q.push(90, 2);
  int out = 0;
  EXPECT_FALSE(q.pop(95, out));
  ASSERT_TRUE(q.pop(100, out));
  EXPECT_EQ(out, 1);
  ASSERT_TRUE(q.pop(100, out));
  EXPECT_EQ(out, 2);
}

}  // namespace
}  // namespace handover
