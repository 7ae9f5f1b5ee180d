#pragma once
// A monotone priority queue for Dijkstra-style explorations over 64-bit costs (private to the
// heuristics): one bucket per key up to kMaxBucketKey, a binary heap above that, so that large
// action costs cannot blow up memory. Keys are non-negative. Pops return the smallest key; within a
// key, the last pushed (deterministic).
#include <algorithm>
#include <cassert>
#include <functional>
#include <utility>
#include <vector>

#include "tamp/pddl/cost.h"

namespace tamp::pddl::detail {

class BucketQueue {
 public:
  static constexpr Cost kMaxBucketKey = 1 << 16;

  void clear() {
    for (std::size_t k = current_; k <= max_used_ && k < buckets_.size(); ++k) buckets_[k].clear();
    overflow_.clear();
    current_ = 0;
    max_used_ = 0;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  void push(Cost key, int value) {
    assert(key >= 0);
    ++size_;
    if (key >= kMaxBucketKey) {
      overflow_.push_back({key, value});
      std::push_heap(overflow_.begin(), overflow_.end(), std::greater<>());
      return;
    }
    const std::size_t k = static_cast<std::size_t>(key);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    buckets_[k].push_back(value);
    current_ = std::min(current_, k);
    max_used_ = std::max(max_used_, k);
  }
  /// (key, value) with the smallest key; the queue must not be empty.
  std::pair<Cost, int> pop() {
    --size_;
    while (current_ <= max_used_ && current_ < buckets_.size() && buckets_[current_].empty())
      ++current_;
    if (current_ <= max_used_ && current_ < buckets_.size()) {
      const int v = buckets_[current_].back();
      buckets_[current_].pop_back();
      return {static_cast<Cost>(current_), v};
    }
    std::pop_heap(overflow_.begin(), overflow_.end(), std::greater<>());
    const auto e = overflow_.back();
    overflow_.pop_back();
    return e;
  }

 private:
  std::vector<std::vector<int>> buckets_;
  std::vector<std::pair<Cost, int>> overflow_;
  std::size_t current_ = 0;
  std::size_t max_used_ = 0;
  std::size_t size_ = 0;
};

}  // namespace tamp::pddl::detail
