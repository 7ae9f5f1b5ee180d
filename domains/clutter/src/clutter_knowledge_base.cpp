#include "tamp/domains/clutter/clutter_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tamp::domains::clutter {

ClutterKnowledgeBase::ClutterKnowledgeBase(const ClutterInstance& instance)
    : known_(&instance), state_(instance) {
  history_.push_back(0);
  initial_blocking_set_size_ = currentBlockingSet().size();
}

std::uint64_t ClutterKnowledgeBase::perceive(const ClutterState& reading) {
  ClutterState seen = reading.over(*known_);
  if (!(seen == state_)) {
    updateBlockingSet(seen);
    state_ = std::move(seen);
    history_.push_back(history_.size());
    no_motion_.clear();  // the robot or the objects around moved
  }
  return configuration();
}

void ClutterKnowledgeBase::updateBlockingSet(const ClutterState& next) {
  if (!blocking_set_) return;
  // Objects that left the table update the set (TargetBlockingSet::leaveTable); an object back on
  // the table, or one the set cannot lose in place, and it is computed again when next asked for.
  for (ObjectId o : next.changedSince(state_)) {
    const bool was_on_table = state_.location(o) == Location::kTable;
    const bool on_table = next.location(o) == Location::kTable;
    if (was_on_table == on_table) continue;
    if (on_table || !blocking_set_->leaveTable(o)) {
      blocking_set_.reset();
      return;
    }
  }
}

const TargetBlockingSet& ClutterKnowledgeBase::blockingSet() const {
  if (!blocking_set_) blocking_set_.emplace(state_);
  return *blocking_set_;
}

const std::vector<ObjectId>& ClutterKnowledgeBase::currentBlockingSet() const {
  return blockingSet().members();
}

void ClutterKnowledgeBase::ownRelation() {
  if (revised_) return;
  revised_ = std::make_unique<ClutterInstance>(*known_);
  known_ = revised_.get();
  state_ = state_.over(*known_);
}

bool ClutterKnowledgeBase::learn(const MotionObstruction& obstruction) {
  blocking_set_.reset();  // the relation may change below
  const ObjectId o = obstruction.primitive.object;
  auto onTable = [&](ObjectId b) { return state_.location(b) == Location::kTable; };
  auto contains = [](const std::vector<ObjectId>& v, ObjectId x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  // Whether b -> o would close a cycle: o must leave before b, so neither would ever be free.
  auto closesCycle = [&](ObjectId b) {
    return contains(clutter::blockingSet(*known_, b, onTable), o);
  };
  // The first way whose objects can all become blockers of o: each still on the table (only
  // that can leave it), not the target (it never leaves), and acyclic. When b -> o would close
  // a cycle but b is graspable now (with o in place), the geometry contradicts b's blockers:
  // they are dropped to make room.
  for (const std::vector<ObjectId>& way : obstruction.ways) {
    const bool clearable = !way.empty() && std::all_of(way.begin(), way.end(), [&](ObjectId b) {
      return b != o && b != known_->target && onTable(b);
    });
    if (!clearable) continue;
    ownRelation();
    ClutterInstance& known = *revised_;
    // b's blockers as they were, for each b whose blockers the geometry contradicts
    std::vector<std::pair<ObjectId, std::vector<ObjectId>>> dropped;
    for (ObjectId b : way)
      if (closesCycle(b) && contains(obstruction.graspable, b)) {
        dropped.emplace_back(b, known.blockers[b]);
        known.blockers[b].clear();
      }
    std::vector<ObjectId> added;
    bool acyclic = true;
    for (ObjectId b : way) {
      if (contains(known.blockers[o], b)) continue;
      acyclic = acyclic && !closesCycle(b);
      added.push_back(b);
    }
    if (!acyclic || added.empty()) {
      for (auto& [b, before] : dropped) known.blockers[b] = std::move(before);
      continue;
    }
    auto& blockers = known.blockers[o];
    blockers.insert(blockers.end(), added.begin(), added.end());
    learned_blockers_ += added.size();
    for (const auto& [b, before] : dropped) dropped_blockers_ += before.size();
    return true;
  }
  int& failures = no_motion_[{o, obstruction.primitive.arm}];
  if (failures >= kNoMotionTries) return false;
  ++failures;
  ++no_motion_noted_;
  return true;
}

void ClutterKnowledgeBase::targetHasAGrasp() {
  ownRelation();
  std::vector<ObjectId>& blockers = revised_->blockers[revised_->target];
  dropped_blockers_ += blockers.size();
  blockers.clear();
  blocking_set_.reset();
}

bool ClutterKnowledgeBase::reachable(ObjectId o, Arm arm) const {
  const auto it = no_motion_.find({o, arm});
  return it == no_motion_.end() || it->second < kNoMotionTries;
}

std::vector<Arm> ClutterKnowledgeBase::reachingArms(ObjectId o) const {
  const Arm closest = known_->objects[o].closest_arm;
  const Arm other = otherArm(closest);
  std::vector<Arm> arms;
  for (Arm arm : {closest, other})
    if (reachable(o, arm)) arms.push_back(arm);
  return arms;
}

std::optional<Arm> ClutterKnowledgeBase::armFor(const ClutterState& state, ObjectId o) const {
  for (Arm arm : reachingArms(o))
    if (!state.held(arm)) return arm;
  return std::nullopt;
}

std::optional<ObjectId> ClutterKnowledgeBase::heldObject() const {
  if (auto o = state_.held(Arm::kLeft)) return o;
  return state_.held(Arm::kRight);
}

std::optional<ObjectId> ClutterKnowledgeBase::ground(std::string_view argument) const {
  const ClutterInstance& inst = instance();
  const ObjectId target = inst.target;
  if (argument == "target") return target;
  if (argument == "held_object") return heldObject();

  // An object already in hand from an interrupted re-arrangement is the one to store first.
  const auto held = heldObject();
  if (held && *held != target &&
      (argument == "blocking_object_closest_to_target" ||
       argument == "blocking_object_closest_to_arms"))
    return held;

  // An object neither arm is believed to reach is no candidate (learn()).
  auto reachedByAnArm = [&](ObjectId o) {
    return reachable(o, Arm::kLeft) || reachable(o, Arm::kRight);
  };
  using Order = TargetBlockingSet::Order;
  // Too large to grasp, and free to move: only such an object can be pushed away.
  if (argument == "largest_blocking_object")
    return blockingSet().first(Order::kLargest, reachedByAnArm);
  if (argument == "blocking_object_closest_to_target")
    return blockingSet().first(Order::kClosestToTarget, reachedByAnArm);
  if (argument == "blocking_object_closest_to_arms")
    return blockingSet().first(Order::kClosestToArms, reachedByAnArm);
  return std::nullopt;
}

}  // namespace tamp::domains::clutter
