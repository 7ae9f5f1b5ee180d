#pragma once
// The Knowledge Base of the multi_clutter domain, one for the workspace that both robots read:
// the current configuration as perceived (exact in the symbolic world) with its history as
// configuration ids, and the grounding of the graph's symbolic arguments for a robot and its
// current target (`target`, `held_object`, `blocking_object_closest_to_robot`: of the objects
// still on the table that must go before this robot can grasp its target, the one closest to the
// robot that it can grasp now).
//
// The blocking relation starts as the instance's (the plane's obstacle sets, which the allocation
// read) and grows with what the motion level finds at run time: when a grasp the plane calls free
// has no way in, the movable objects the arm and the open hand meet (GraspObstruction) become
// obstacles of (robot, object), so the next graph or plan re-arranges them first. Not learnt:
// targets (a task retrieves them, none re-arranges them), objects off the table and objects the
// robot cannot grasp (it could not clear them). An object in the way that must itself wait
// (transitively) for the grasped one would close a cycle (neither would ever be free): when the
// motion level found it graspable now, the geometry contradicts what it waits for (the plane's
// enlarged triangle of a neighbour beside a re-arranged object holds that object), so its obstacles
// are dropped and it goes first; when it found the movable objects in the neighbour's own way and
// the grasped one is not among them, those become the neighbour's obstacles instead; else it is
// not learnt. What is in a neighbour's own way is learnt for it as for the grasped object, and an
// object the motion level found a way in to now waits for nothing (its obstacles are dropped). A
// target in the way is freed by the same rule (when it waits for the object and has a way in now,
// its obstacles are dropped, so its task grasps it next), and is never learnt as an obstacle. When
// nothing could be learnt, the KB believes the robot has no way in to the object in this
// configuration (until anything moves): the loops neither ground a grasp of it by that robot nor
// write its reach, so they try another object, another order or the other robot. The KB reads the
// world's instance in place and copies it when it first learns. Both loops read this one KB.
//
// Executions teach it too (execution_failures.h), for both loops alike: a primitive whose
// execution found no motion ExecutionFailures::kTries times in a configuration is believed without
// motion there until anything moves: a grasp as a grasp without a way in (above), a store or
// retrieval as the robot unable to put down what it holds (placeBlocked: TMP-IDAN grounds no place
// or lift for it, the PDDL problem says (place-blocked ?r)), so the loops try another object, the
// other robot, or end. Failures the world's failure model drew (actuation errors) teach nothing.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "tamp/domains/execution_failures.h"
#include "tamp/domains/multi_clutter/multi_clutter_state.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

class MultiClutterKnowledgeBase {
 public:
  /// `instance` must outlive the KB.
  explicit MultiClutterKnowledgeBase(const MultiClutterInstance& instance);
  // state_ refers to the KB's relation: a copy would refer to the original's.
  MultiClutterKnowledgeBase(const MultiClutterKnowledgeBase&) = delete;
  MultiClutterKnowledgeBase& operator=(const MultiClutterKnowledgeBase&) = delete;

  /// Scene perception's new reading: a new configuration id when anything moved.
  std::uint64_t perceive(const MultiClutterState& reading);
  std::uint64_t configuration() const { return history_ - 1; }
  const MultiClutterState& state() const { return state_; }
  /// The world's instance with the blocking relation as the KB knows it now.
  const MultiClutterInstance& instance() const { return *instance_; }
  /// Learns what was in the way of `obstruction.grasp` (header comment): true when an obstacle
  /// was added, or the grasp was noted as without a way in here, so planning again can give
  /// something else; false when it was noted already.
  bool learn(const GraspObstruction& obstruction);
  /// Whether the KB believes `robot` has no way in to `object` in this configuration.
  bool noWayIn(RobotId robot, ObjectId object) const {
    return no_way_in_.count({robot, object}) > 0;
  }
  /// An execution of `p` found no motion from the configuration perceived last (the one it was
  /// executed from): from the ExecutionFailures::kTries-th such failure there, `p` is believed
  /// without motion in it (header comment). True when that belief is new.
  bool executionFailed(const Primitive& p);
  /// From now on, every execution of `world` that fails for want of a motion (not by the failure
  /// model's draw) is an executionFailed here. `world` must outlive the KB.
  void learnFromExecutions(MultiClutterWorld& world);
  /// Whether the KB believes `robot` cannot put down what it holds in this configuration.
  bool placeBlocked(RobotId robot) const { return place_blocked_.count(robot) > 0; }
  /// Beliefs learnt from failed executions (executionFailed returned true).
  std::size_t learnedFromExecutions() const { return learned_from_executions_; }
  /// Obstacles learnt from the motion level, over every (robot, object).
  std::size_t learnedBlockers() const { return learned_blockers_; }
  /// Grasps noted as without a way in (nothing learnable in the way).
  std::size_t noMotionNoted() const { return no_motion_noted_; }
  /// Obstacles dropped because the motion level found the object they block graspable.
  std::size_t droppedBlockers() const { return dropped_blockers_; }

  /// Objects on the table that must leave before `robot` can grasp `target`, blockers first.
  std::vector<ObjectId> blockingSet(RobotId robot, ObjectId target) const;
  /// Grounds a symbolic argument for `robot` working on `target`; nothing when no object fits.
  std::optional<ObjectId> ground(std::string_view argument, RobotId robot, ObjectId target) const;

 private:
  const std::vector<ObjectId>& closure(RobotId robot, ObjectId target) const;
  /// From now on instance_ is the KB's own copy of the relation.
  void revise();

  const MultiClutterInstance* instance_;
  std::unique_ptr<MultiClutterInstance> revised_;  // instance_ once the KB learnt something
  MultiClutterState state_;
  std::size_t learned_blockers_ = 0, no_motion_noted_ = 0, dropped_blockers_ = 0;
  std::size_t learned_from_executions_ = 0;
  std::set<std::pair<RobotId, ObjectId>> no_way_in_;  // in this configuration
  std::set<RobotId> place_blocked_;                   // in this configuration
  ExecutionFailures failed_;                          // by configuration and primitive
  std::uint64_t history_ = 1;                         // configurations seen
  mutable std::map<std::pair<RobotId, ObjectId>, std::vector<ObjectId>> closures_;
};

}  // namespace tamp::domains::multi_clutter
