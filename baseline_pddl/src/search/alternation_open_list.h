#pragma once
// The open lists of the satisficing searches (private to search/): Fast Downward's alternation
// open list. One sub-list per heuristic, and with preferred operators a second, preferred-only
// sub-list per heuristic that receives only entries reached by a preferred operator. Each pop
// takes from the non-empty sub-list that has been used least (ties: the first); boost() lowers the
// use count of the preferred-only lists by `amount`, so that after progress they are taken from
// `amount` times in a row (Richter & Helmert 2009, "Preferred operators and deferred evaluation
// in satisficing planning"). Within a sub-list: smallest key first, then first in, first out.
#include <cstddef>
#include <queue>
#include <vector>

#include "tamp/pddl/cost.h"

namespace tamp::pddl::detail {

template <class Entry>
class AlternationOpenList {
 public:
  /// `keys` sub-lists of each kind; preferred-only lists exist when `with_preferred`.
  AlternationOpenList(int keys, bool with_preferred)
      : keys_(keys),
        lists_(static_cast<std::size_t>(with_preferred ? 2 * keys : keys)),
        priorities_(lists_.size(), 0) {}

  /// Inserts `entry` with one key per heuristic (`key[i]` for sub-list i); into the preferred-only
  /// lists too when `preferred`. A key of kInfiniteCost keeps the entry out of that sub-list.
  void insert(const Entry& entry, const Cost* key, bool preferred) {
    for (int i = 0; i < keys_; ++i) {
      if (key[i] == kInfiniteCost) continue;
      lists_[static_cast<std::size_t>(i)].push({key[i], seq_, entry});
      if (preferred && static_cast<int>(lists_.size()) > keys_)
        lists_[static_cast<std::size_t>(keys_ + i)].push({key[i], seq_, entry});
    }
    ++seq_;
  }
  bool empty() const {
    for (const auto& l : lists_)
      if (!l.empty()) return false;
    return true;
  }
  /// The entry of the least used non-empty sub-list; the list must not be empty.
  Entry pop() {
    std::size_t best = lists_.size();
    for (std::size_t i = 0; i < lists_.size(); ++i)
      if (!lists_[i].empty() && (best == lists_.size() || priorities_[i] < priorities_[best]))
        best = i;
    ++priorities_[best];
    const Entry e = lists_[best].top().entry;
    lists_[best].pop();
    return e;
  }
  void boost(int amount) {
    for (std::size_t i = static_cast<std::size_t>(keys_); i < lists_.size(); ++i)
      priorities_[i] -= amount;
  }
  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& l : lists_) n += l.size();
    return n;
  }

 private:
  struct Item {
    Cost key;
    long long seq;
    Entry entry;
    bool operator>(const Item& o) const { return key != o.key ? key > o.key : seq > o.seq; }
  };
  int keys_;
  long long seq_ = 0;
  std::vector<std::priority_queue<Item, std::vector<Item>, std::greater<>>> lists_;
  std::vector<long long> priorities_;
};

}  // namespace tamp::pddl::detail
