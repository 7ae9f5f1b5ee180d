#include "tamp/domains/clutter/target_blocking_set.h"

#include <algorithm>
#include <cmath>

namespace tamp::domains::clutter {

TargetBlockingSet::TargetBlockingSet(const ClutterState& state) : instance_(&state.instance()) {
  const ClutterInstance& inst = *instance_;
  auto onTable = [&](ObjectId o) { return state.location(o) == Location::kTable; };
  ids_ = blockingSet(inst, inst.target, onTable);
  const auto k = static_cast<std::uint32_t>(ids_.size());
  index_.reserve(k);
  for (std::uint32_t m = 0; m < k; ++m) index_.emplace_back(ids_[m], m);
  std::sort(index_.begin(), index_.end());

  // Every blocker of a member still on the table is a member too (or the target, which leaves
  // last): counting the blockers on the table and linking them to what they block is local.
  blocked_by_.assign(k, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // (blocker, blocked)
  for (std::uint32_t m = 0; m < k; ++m)
    for (ObjectId b : inst.blockers[ids_[m]]) {
      if (!onTable(b)) continue;
      ++blocked_by_[m];
      if (const auto mb = memberOf(b)) edges.emplace_back(*mb, m);
    }
  blocks_begin_.assign(k + 1, 0);
  for (const auto& [b, m] : edges) ++blocks_begin_[b + 1];
  for (std::uint32_t m = 0; m < k; ++m) blocks_begin_[m + 1] += blocks_begin_[m];
  blocks_.resize(edges.size());
  std::vector<std::uint32_t> next(blocks_begin_.begin(), blocks_begin_.end() - 1);
  for (const auto& [b, m] : edges) blocks_[next[b]++] = m;

  target_tie_.assign(k, -1);
  const std::vector<ObjectId>& direct = inst.blockers[inst.target];
  for (std::size_t i = 0; i < direct.size(); ++i)
    if (const auto m = memberOf(direct[i]); m && target_tie_[*m] < 0)
      target_tie_[*m] = static_cast<std::int64_t>(i);

  removed_.assign(k, 0);
  for (std::uint32_t m = 0; m < k; ++m)
    if (blocked_by_[m] == 0) becameFree(m);
}

std::optional<std::uint32_t> TargetBlockingSet::memberOf(ObjectId o) const {
  const auto it = std::lower_bound(index_.begin(), index_.end(), o,
                                   [](const auto& entry, ObjectId id) { return entry.first < id; });
  if (it == index_.end() || it->first != o) return std::nullopt;
  return it->second;
}

// The entries of a free member, by Order; the keys are the ones the knowledge base compares.
template <typename F>
void TargetBlockingSet::forEachEntry(std::uint32_t member, F&& f) const {
  const ClutterObject& obj = instance_->objects[ids_[member]];
  if (obj.large) {
    f(Order::kLargest, Entry{-obj.radius, member, member});
    return;
  }
  f(Order::kClosestToArms, Entry{obj.distance_to_arm, member, member});
  if (target_tie_[member] >= 0) {
    const ClutterObject& t = instance_->objects[instance_->target];
    f(Order::kClosestToTarget, Entry{std::hypot(obj.x - t.x, obj.y - t.y),
                                     static_cast<std::uint32_t>(target_tie_[member]), member});
  }
}

void TargetBlockingSet::becameFree(std::uint32_t member) {
  forEachEntry(member,
               [&](Order order, const Entry& e) { free_[static_cast<int>(order)].insert(e); });
}

bool TargetBlockingSet::leaveTable(ObjectId o) {
  const auto m = memberOf(o);
  if (!m) return o != instance_->target;
  if (removed_[*m]) return true;
  if (blocked_by_[*m] > 0) return false;  // the set may lose what was reached through it
  removed_[*m] = 1;
  ++removed_count_;
  members_stale_ = true;
  forEachEntry(*m, [&](Order order, const Entry& e) { free_[static_cast<int>(order)].erase(e); });
  for (std::uint32_t i = blocks_begin_[*m]; i < blocks_begin_[*m + 1]; ++i) {
    const std::uint32_t d = blocks_[i];
    if (--blocked_by_[d] == 0) becameFree(d);
  }
  return true;
}

std::optional<ObjectId> TargetBlockingSet::first(
    Order order, const std::function<bool(ObjectId)>& accept) const {
  for (const Entry& e : free_[static_cast<int>(order)])
    if (accept(ids_[e.member])) return ids_[e.member];
  return std::nullopt;
}

const std::vector<ObjectId>& TargetBlockingSet::members() const {
  if (members_stale_) {
    members_.clear();
    for (std::size_t m = 0; m < ids_.size(); ++m)
      if (!removed_[m]) members_.push_back(ids_[m]);
    members_stale_ = false;
  }
  return members_;
}

}  // namespace tamp::domains::clutter
