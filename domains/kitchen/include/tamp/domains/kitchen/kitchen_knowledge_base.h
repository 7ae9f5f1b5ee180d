#pragma once
// The Knowledge Base of the kitchen domain (paper 6.1.3): the state as perceived and the layout's
// facts that ground the graph's arguments: which radish is in front of which cabbage (and so must
// be moved aside and put back), the best arm for an item (computed at run time: a free arm that
// reaches it, the nearer shoulder first), the base pose (area) of every place, a free dishwasher
// pose, what is washed, cooked and served; and, for TMP-IDAN, the serving the live graph prepares
// (which cabbage, glass and plate). Both planners read this one KB; in the symbolic world
// perception is exact.
#include <cstdint>
#include <optional>

#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_state.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"

namespace tamp::domains::kitchen {

/// One serving, the work of one graph: a cabbage to wash, cook and serve on `plate`, a glass to
/// wash and put in the cup pose next to it.
struct Serving {
  int cabbage = 0, glass = 0, plate = 0;
};

/// The best free arm to pick `item` where it is in `state`: one that reaches its place, the one
/// whose shoulder is nearer when both do, the right one on a tie. Nothing when no free arm
/// reaches it (or it is in a hand).
std::optional<Arm> bestArm(const KitchenLayout& layout, const KitchenState& state,
                           const Item& item);
/// The same for an item on `place` with the hands `held` (by Arm) holding what they hold.
std::optional<Arm> bestArm(const KitchenLayout& layout, const Place& place,
                           const std::optional<Item> (&held)[2]);

class KitchenKnowledgeBase {
 public:
  KitchenKnowledgeBase(const KitchenLayout& layout, const KitchenState& start);
  /// Scene perception's new reading: a new configuration id when anything changed.
  std::uint64_t perceive(const KitchenState& reading);
  std::uint64_t configuration() const { return configurations_; }
  const KitchenState& state() const { return state_; }
  const KitchenLayout& layout() const { return layout_; }
  bool goalReached() const { return state_.tableSet(); }

  /// The radish in front of `cabbage` that is at its initial pose now (it must be moved first).
  std::optional<int> obstructingRadish(int cabbage) const;
  /// The best free arm to pick `item` now (kitchen::bestArm on the KB's state).
  std::optional<Arm> bestArm(const Item& item) const {
    return kitchen::bestArm(layout_, state_, item);
  }
  /// A free pose on the dishwasher; nothing when both are taken.
  std::optional<Place> freeDishwasherPose() const;

  /// TMP-IDAN's serving: chosen when a graph starts (the next cabbage still at its initial pose,
  /// the next glass and plate in order), cleared when the graph ends.
  const std::optional<Serving>& serving() const { return serving_; }
  Serving& beginServing();
  Serving* currentServing() { return serving_ ? &*serving_ : nullptr; }
  void endServing() { serving_.reset(); }

  /// The motion level's news: the symbolic layout is known exactly, so nothing is ever learned.
  bool learn(const KitchenObstruction& obstruction);
  std::size_t obstructionsLearned() const { return 0; }

 private:
  const KitchenLayout& layout_;
  KitchenState state_;
  std::uint64_t configurations_ = 0;
  std::optional<Serving> serving_;
  int next_cabbage_ = 0, next_glass_ = 0, next_plate_ = 0;  // cursors: each is used once
};

}  // namespace tamp::domains::kitchen
