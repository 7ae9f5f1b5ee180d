#pragma once
// The Knowledge Base of the multi_clutter domain, one for the workspace that both robots read:
// the current configuration as perceived (exact in the symbolic world) with its history as
// configuration ids, and the grounding of the graph's symbolic arguments for a robot and its
// current target (`target`, `held_object`, `blocking_object_closest_to_robot`: of the objects
// still on the table that must go before this robot can grasp its target, the one closest to the
// robot that it can grasp now).

#include <cstdint>
#include <map>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_state.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

class MultiClutterKnowledgeBase {
 public:
  /// `instance` must outlive the KB.
  explicit MultiClutterKnowledgeBase(const MultiClutterInstance& instance);

  /// Scene perception's new reading: a new configuration id when anything moved.
  std::uint64_t perceive(const MultiClutterState& reading);
  std::uint64_t configuration() const { return history_ - 1; }
  const MultiClutterState& state() const { return state_; }
  const MultiClutterInstance& instance() const { return *instance_; }
  /// The symbolic world finds nothing in the way that the relation does not say: no learning.
  bool learn(const NoObstruction&) { return false; }

  /// Objects on the table that must leave before `robot` can grasp `target`, blockers first.
  std::vector<ObjectId> blockingSet(RobotId robot, ObjectId target) const;
  /// Grounds a symbolic argument for `robot` working on `target`; nothing when no object fits.
  std::optional<ObjectId> ground(std::string_view argument, RobotId robot, ObjectId target) const;

 private:
  const std::vector<ObjectId>& closure(RobotId robot, ObjectId target) const;

  const MultiClutterInstance* instance_;
  MultiClutterState state_;
  std::uint64_t history_ = 1;  // configurations seen
  mutable std::map<std::pair<RobotId, ObjectId>, std::vector<ObjectId>> closures_;
};

}  // namespace tamp::domains::multi_clutter
