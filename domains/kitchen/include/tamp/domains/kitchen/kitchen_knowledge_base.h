#pragma once
// The Knowledge Base of the kitchen domain (paper 6.1.3): the state as perceived and the layout's
// facts that ground the graph's arguments: which radish is in front of which cabbage (and so must
// be moved aside and put back), the best arm for an item (computed at run time: a free arm that
// reaches it, the nearer shoulder first), the base pose (area) of every place, a free dishwasher
// pose, what is washed, cooked and served; and, for TMP-IDAN, the serving the live graph prepares
// (which cabbage, glass and plate). Both planners read this one KB; in the symbolic world
// perception is exact.
//
// What execution finds is learned here, for both loops alike: a primitive whose execution failed
// (or whose in-the-loop query found no motion) ExecutionFailures::kTries times in one
// configuration is known infeasible there from then on. For a drive the configuration is where
// the base stands, what the hands hold and where every item is; for a pick or place, what can
// change the arm's way there: the place and what stands in its approach
// (KitchenLayout::inApproachTo; it is made from its area's base pose). An arm without motion at a
// place in kTries configurations of its approach is taken to have none there in any. TMP-IDAN's
// grounding takes the other arm for a pick, or finds the arc without motion; the PDDL problem says
// it as `(no-motion ?arm ?place)` and `(no-route ?from ?to)` (kitchen.pddl), so the next plan takes
// another way.
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tamp/domains/execution_failures.h"
#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_state.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"

namespace tamp::domains::kitchen {

/// What the knowledge base knows infeasible in the configuration now, as the PDDL problem says it.
struct KitchenLearned {
  std::vector<Area> no_route;  ///< drives from the base's area now
  /// No pick from nor place on `place` by `arm`: while what stands in the place's approach
  /// stays as it is now (KitchenLayout::inApproachTo), or `anywhere`.
  struct NoMotion {
    Arm arm;
    Place place;
    bool anywhere;
  };
  std::vector<NoMotion> no_motion;
};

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

  /// The in-the-loop simulation's news. A query of the simulator that found no motion counts as a
  /// failed execution of its primitive in the state it was asked in (another query draws again):
  /// true when it was counted (ask again, or take another way once it is known infeasible).
  /// A refusal by the layout, known exactly, or of a primitive already known infeasible there
  /// teaches nothing: false.
  bool learn(const KitchenObstruction& obstruction);
  /// An execution of `p` from `before` failed: after ExecutionFailures::kTries such failures (or
  /// queries without motion) in that configuration `p` is known infeasible there.
  void executionFailed(const KitchenState& before, const Primitive& p);
  /// Whether `p` is known to have no motion in `state` (learned from failed executions).
  bool knownInfeasible(const KitchenState& state, const Primitive& p) const;
  /// What is known infeasible in the KB's configuration now, picks and places at any area
  /// (what the PDDL problem says).
  KitchenLearned learnedNow() const;
  /// Whether anything was learned (grounding checks knownInfeasible only then).
  bool learnedAny() const { return learned_ > 0; }
  /// Primitives learned infeasible (in some configuration).
  std::size_t obstructionsLearned() const { return learned_; }

 private:
  /// One more failure of `p` from `from`; false when it was known infeasible there already.
  bool countFailure(const KitchenState& from, const Primitive& p);
  /// The configuration `p` is learned under (file comment); nothing for a primitive without
  /// motion or a pick of an item on no place.
  std::optional<std::string> configurationKey(const KitchenState& s, const Primitive& p) const;
  /// Whether `arm` is known to have no motion at `place` in every configuration.
  bool anywhere(Arm arm, const Place& place) const;
  const KitchenLayout& layout_;
  KitchenState state_;
  std::uint64_t configurations_ = 0;
  std::optional<Serving> serving_;
  int next_cabbage_ = 0, next_glass_ = 0, next_plate_ = 0;  // cursors: each is used once
  ExecutionFailures failed_executions_;  // executions and queries, by configuration and primitive
  std::unordered_map<std::string, std::vector<Primitive>> infeasible_;  // by configuration key
  // By arm and place: the approach configurations a pick or place there was learned in.
  std::unordered_map<std::string, std::vector<std::string>> approach_configurations_;
  std::vector<std::pair<Arm, Place>> anywhere_;
  std::size_t learned_ = 0;
};

}  // namespace tamp::domains::kitchen
