#pragma once
// The target's blocking set (ClutterState::currentBlockingSet) kept up to date while objects
// leave the table, with its free members ordered by the keys the knowledge base grounds with
// (largest, closest to the arms, closest to the target). Built from scratch in time linear in the
// set and its blocking edges; then an object leaving the table costs what it blocked, and a query
// the members it skips, never the size of the table: everything is indexed by the position of a
// member in the set, not by object id.
//
// Only a free member leaving keeps the set exact (nothing was reached through it, so the set and
// its blockers-first order lose that one object). Anything else that changes which objects are on
// the table (an object back on it, a blocked member or the target leaving) or the relation, and
// the owner builds the set again: leaveTable() says so.

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {

class TargetBlockingSet {
 public:
  /// The orders of the free members the knowledge base grounds with.
  enum class Order : std::uint8_t {
    kLargest,          ///< large members only, the widest first
    kClosestToArms,    ///< graspable members, the nearest their closest arm first
    kClosestToTarget,  ///< graspable direct blockers of the target, the nearest it first
  };

  /// The blocking set of `state`'s target over `state`'s relation and locations.
  explicit TargetBlockingSet(const ClutterState& state);

  /// The members still on the table, blockers first (ClutterState::currentBlockingSet's order).
  const std::vector<ObjectId>& members() const;
  std::size_t size() const { return ids_.size() - removed_count_; }
  /// `o` left the table. True when the set is still exact (o was free, or no member and not the
  /// target); false when it must be built again.
  bool leaveTable(ObjectId o);
  /// The first free member in `order` that `accept`s; ties in the key go to the member the
  /// from-scratch scan meets first (the set's order, or the target's blocker list).
  std::optional<ObjectId> first(Order order, const std::function<bool(ObjectId)>& accept) const;

 private:
  struct Entry {
    double key;
    std::uint32_t tie;  // position in the scan the order replaces
    std::uint32_t member;
    bool operator<(const Entry& other) const {
      return key < other.key || (key == other.key && tie < other.tie);
    }
  };
  std::optional<std::uint32_t> memberOf(ObjectId o) const;
  template <typename F>
  void forEachEntry(std::uint32_t member, F&& f) const;
  void becameFree(std::uint32_t member);

  const ClutterInstance* instance_;
  std::vector<ObjectId> ids_;  // by member: the object, in the set's order
  // (object, member) sorted by object: an object's member without an array over the table
  std::vector<std::pair<ObjectId, std::uint32_t>> index_;
  std::vector<std::uint32_t> blocked_by_;  // by member: its blockers still on the table
  // by member: the members it blocks, in blocks_[blocks_begin_[m] .. blocks_begin_[m + 1])
  std::vector<std::uint32_t> blocks_begin_, blocks_;
  std::vector<std::int64_t> target_tie_;  // by member: first index in the target's blockers, or -1
  std::vector<char> removed_;
  std::size_t removed_count_ = 0;
  std::set<Entry> free_[3];  // by Order
  mutable std::vector<ObjectId> members_;
  mutable bool members_stale_ = true;
};

}  // namespace tamp::domains::clutter
