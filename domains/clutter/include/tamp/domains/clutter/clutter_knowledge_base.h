#pragma once
// The Knowledge Base of the clutter domain (paper section 5.1.1): the current configuration as
// perceived, its history as configuration ids, and the facts derived from geometry that ground
// the graph's symbolic arguments (which blocker is largest, closest to the target, closest to
// the arms). In the symbolic world perception is exact: the KB reads the world's state.

#include <optional>
#include <string_view>
#include <vector>

#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {

class ClutterKnowledgeBase {
 public:
  explicit ClutterKnowledgeBase(const ClutterInstance& instance);

  /// Scene perception's new reading: a new configuration id when anything moved.
  std::uint64_t perceive(const ClutterState& reading);
  std::uint64_t configuration() const { return history_.size() - 1; }
  std::size_t configurationsSeen() const { return history_.size(); }
  const ClutterState& state() const { return state_; }
  const ClutterInstance& instance() const { return state_.instance(); }
  /// Size of the target's blocking set at the start of the run.
  std::size_t initialBlockingSetSize() const { return initial_blocking_set_size_; }

  /// Grounds a symbolic argument of the graph (`target`, `largest_blocking_object`,
  /// `blocking_object_closest_to_target`, `blocking_object_closest_to_arms`, `held_object`);
  /// nothing when no object fits.
  std::optional<ObjectId> ground(std::string_view argument) const;

 private:
  std::optional<ObjectId> heldObject() const;
  ClutterState state_;
  std::vector<std::uint64_t> history_;  // one entry per configuration seen
  std::size_t initial_blocking_set_size_ = 0;
};

}  // namespace tamp::domains::clutter
