#pragma once
// The Knowledge Base of the clutter domain (paper section 5.1.1): the current configuration as
// perceived, its history as configuration ids, and the facts derived from geometry that ground
// the graph's symbolic arguments (which blocker is largest, closest to the target, closest to
// the arms). In the symbolic world perception is exact: the KB reads the world's state.
//
// The blocking relation starts as the instance's and grows with what the motion level finds at
// run time (paper 6.1.1: when a grasp has no feasible motion, identify what blocks it): the
// objects in the way of a grasp or push that had no motion become blockers of its object, as long
// as the relation stays acyclic. When an object in the way waits (transitively) for the object
// itself, which would close a cycle, but the motion level found it graspable now, its blockers
// are dropped and it goes first (a large box with neighbours in its push path: the paper's real
// run removed "few objects around the white box" before pushing it). When every way would close
// a cycle because an object of it waits for the object directly, by one of several ways its own
// failed query offered, that object gives way: it takes its next way that keeps the relation
// acyclic (what the object queried now meets is measured; the other's way was a choice), once per
// pair of objects. When nothing movable was in
// the way, the query may still succeed another time (IK and OMPL sample): the KB counts such
// failures of an arm on an object, and after `kNoMotionTries` of them in one configuration believes
// the arm cannot reach it, until the configuration changes. Both planners read this one KB.
//
// A step of a run costs what changed, not the size of the table: the KB reads the world's instance
// in place and copies it only when it first revises the relation, and it keeps the target's
// blocking set with its free members in grounding order (TargetBlockingSet), updated as objects
// leave the table instead of computed again per query.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "tamp/domains/clutter/clutter_state.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/target_blocking_set.h"

namespace tamp::domains::clutter {

class ClutterKnowledgeBase {
 public:
  /// Failed motion queries of an arm on an object, with nothing movable in the way, before the
  /// KB believes the arm cannot reach it in this configuration.
  static constexpr int kNoMotionTries = 3;

  /// `instance` must outlive the KB (it is read in place until the relation is revised).
  explicit ClutterKnowledgeBase(const ClutterInstance& instance);
  ClutterKnowledgeBase(ClutterInstance&&) = delete;
  // state_ refers to *known_: a copy would refer to the original's.
  ClutterKnowledgeBase(const ClutterKnowledgeBase&) = delete;
  ClutterKnowledgeBase& operator=(const ClutterKnowledgeBase&) = delete;

  /// Scene perception's new reading: a new configuration id when anything moved.
  std::uint64_t perceive(const ClutterState& reading);
  std::uint64_t configuration() const { return history_.size() - 1; }
  std::size_t configurationsSeen() const { return history_.size(); }
  /// Where every object is, over the KB's blocking relation (instance() below).
  const ClutterState& state() const { return state_; }
  /// The world's instance with the blocking relation as the KB knows it now.
  const ClutterInstance& instance() const { return *known_; }
  /// The target's blocking set now, over the KB's relation (ClutterState::currentBlockingSet):
  /// computed once per configuration and relation, however often the loops ask.
  const std::vector<ObjectId>& currentBlockingSet() const;
  /// Size of the target's blocking set at the start of the run.
  std::size_t initialBlockingSetSize() const { return initial_blocking_set_size_; }

  /// Learns why `obstruction.primitive` had no motion (header comment); true when planning
  /// again can give something else (a new blocker, or a failure counted below the limit).
  bool learn(const MotionObstruction& obstruction);
  /// The motion planner found a grasp of the target where the relation calls it blocked
  /// (target_grasp_query.h): the geometry contradicts the target's blockers, which are dropped
  /// (counted in droppedBlockers()).
  void targetHasAGrasp();
  /// Whether the KB still believes `arm` can reach `o` in this configuration.
  bool reachable(ObjectId o, Arm arm) const;
  /// The arms believed to reach `o`, the closest first (the paper grounds a pick to the closest
  /// arm, 6.1.1).
  std::vector<Arm> reachingArms(ObjectId o) const;
  /// The arm to ground a grasp or push of `o` to in `state`: the first of reachingArms(o) whose
  /// hand is empty.
  std::optional<Arm> armFor(const ClutterState& state, ObjectId o) const;
  /// Blocking edges learned.
  std::size_t learnedBlockers() const { return learned_blockers_; }
  /// Failed queries counted against an arm (nothing learnable in the way).
  std::size_t noMotionNoted() const { return no_motion_noted_; }
  /// Blocking edges dropped because the geometry contradicted them (learn()).
  std::size_t droppedBlockers() const { return dropped_blockers_; }

  /// Grounds a symbolic argument of the graph (`target`, `largest_blocking_object`,
  /// `blocking_object_closest_to_target`, `blocking_object_closest_to_arms`, `held_object`);
  /// nothing when no object fits.
  std::optional<ObjectId> ground(std::string_view argument) const;

 private:
  std::optional<ObjectId> heldObject() const;
  void updateBlockingSet(const ClutterState& next);
  const TargetBlockingSet& blockingSet() const;
  void ownRelation();
  bool onTable(ObjectId o) const;
  /// Whether `a` waits for `b` in the relation (b is in a's blocking set on the table).
  bool waitsFor(ObjectId a, ObjectId b) const;
  /// Whether every object of `way` can become a blocker of `of`: on the table, not `of`, not
  /// the target.
  bool clearable(const std::vector<ObjectId>& way, ObjectId of) const;
  /// learn()'s last resort when every way of o's query would close a cycle: ways[chosen]'s
  /// objects that wait for o directly, by a way the KB chose among their own query's, take their
  /// next way that keeps the relation acyclic, and o learns ways[chosen]; once per pair.
  bool giveWay(ObjectId o, const std::vector<std::vector<ObjectId>>& ways, std::size_t chosen);
  // One way learned: the object, its query's ways, the way chosen, the blockers it added.
  struct LearnedWay {
    ObjectId object;
    std::vector<std::vector<ObjectId>> ways;
    std::size_t chosen;
    std::vector<ObjectId> added;
  };
  std::vector<LearnedWay> learned_;
  std::set<std::pair<ObjectId, ObjectId>> given_way_;  // (b, o): b's choice gave way to o
  const ClutterInstance* known_;
  std::unique_ptr<ClutterInstance> revised_;               // known_ once the relation changed
  mutable std::optional<TargetBlockingSet> blocking_set_;  // empty: to compute
  ClutterState state_;
  std::vector<std::uint64_t> history_;                 // one entry per configuration seen
  std::map<std::pair<ObjectId, Arm>, int> no_motion_;  // failures in this configuration
  std::size_t initial_blocking_set_size_ = 0;
  std::size_t learned_blockers_ = 0, no_motion_noted_ = 0, dropped_blockers_ = 0;
};

}  // namespace tamp::domains::clutter
