#pragma once
// Module outputs in flight: each becomes visible at its ready time (call time + latency), in order.
#include <deque>
#include <utility>

namespace handover {

template <typename T>
class DelayedQueue {
 public:
  void push(long ready_tick, T value) { items_.emplace_back(ready_tick, std::move(value)); }
  // Pops the next output ready by `tick` into `out`.
  bool pop(long tick, T& out) {
    if (items_.empty() || items_.front().first > tick) return false;
    out = std::move(items_.front().second);
    items_.pop_front();
    return true;
  }

 private:
  std::deque<std::pair<long, T>> items_;
};

}  // namespace handover
