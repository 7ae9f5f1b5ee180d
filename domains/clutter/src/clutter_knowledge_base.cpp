#include "tamp/domains/clutter/clutter_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tamp::domains::clutter {

ClutterKnowledgeBase::ClutterKnowledgeBase(const ClutterInstance& instance)
    : known_(instance), state_(known_) {
  history_.push_back(0);
  initial_blocking_set_size_ = currentBlockingSet().size();
}

std::uint64_t ClutterKnowledgeBase::perceive(const ClutterState& reading) {
  ClutterState seen = reading.over(known_);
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
  // A free object leaving the table leaves the blocking set and nothing else: nothing was reached
  // through it, since none of its blockers is on the table. Anything else (an object back on the
  // table, one that left while blocked) and the set is computed again when next asked for.
  std::vector<ObjectId> left;
  for (ObjectId o : next.changedSince(state_)) {
    const bool was_on_table = state_.location(o) == Location::kTable;
    if (next.location(o) == Location::kTable || (was_on_table && !state_.isFree(o))) {
      blocking_set_.reset();
      return;
    }
    if (was_on_table) left.push_back(o);
  }
  std::erase_if(*blocking_set_,
                [&](ObjectId o) { return std::find(left.begin(), left.end(), o) != left.end(); });
}

const std::vector<ObjectId>& ClutterKnowledgeBase::currentBlockingSet() const {
  if (!blocking_set_) blocking_set_ = state_.currentBlockingSet();
  return *blocking_set_;
}

bool ClutterKnowledgeBase::learn(const MotionObstruction& obstruction) {
  blocking_set_.reset();  // the relation may change below
  const ObjectId o = obstruction.primitive.object;
  auto onTable = [&](ObjectId b) { return state_.location(b) == Location::kTable; };
  auto contains = [](const std::vector<ObjectId>& v, ObjectId x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  // Whether b -> o would close a cycle: o must leave before b, so neither would ever be free.
  auto closesCycle = [&](ObjectId b) { return contains(blockingSet(known_, b, onTable), o); };
  // The first way whose objects can all become blockers of o: each still on the table (only
  // that can leave it), not the target (it never leaves), and acyclic. When b -> o would close
  // a cycle but b is graspable now (with o in place), the geometry contradicts b's blockers:
  // they are dropped to make room.
  for (const std::vector<ObjectId>& way : obstruction.ways) {
    const bool clearable = !way.empty() && std::all_of(way.begin(), way.end(), [&](ObjectId b) {
      return b != o && b != known_.target && onTable(b);
    });
    if (!clearable) continue;
    // b's blockers as they were, for each b whose blockers the geometry contradicts
    std::vector<std::pair<ObjectId, std::vector<ObjectId>>> dropped;
    for (ObjectId b : way)
      if (closesCycle(b) && contains(obstruction.graspable, b)) {
        dropped.emplace_back(b, known_.blockers[b]);
        known_.blockers[b].clear();
      }
    std::vector<ObjectId> added;
    bool acyclic = true;
    for (ObjectId b : way) {
      if (contains(known_.blockers[o], b)) continue;
      acyclic = acyclic && !closesCycle(b);
      added.push_back(b);
    }
    if (!acyclic || added.empty()) {
      for (auto& [b, before] : dropped) known_.blockers[b] = std::move(before);
      continue;
    }
    auto& blockers = known_.blockers[o];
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

bool ClutterKnowledgeBase::reachable(ObjectId o, Arm arm) const {
  const auto it = no_motion_.find({o, arm});
  return it == no_motion_.end() || it->second < kNoMotionTries;
}

std::vector<Arm> ClutterKnowledgeBase::reachingArms(ObjectId o) const {
  const Arm closest = known_.objects[o].closest_arm;
  const Arm other = closest == Arm::kLeft ? Arm::kRight : Arm::kLeft;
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

  auto onTable = [&](ObjectId o) { return state_.location(o) == Location::kTable; };
  std::optional<ObjectId> best;
  double best_key = std::numeric_limits<double>::infinity();
  auto consider = [&](ObjectId o, double key) {
    // An object neither arm is believed to reach is no candidate (learn()).
    if (!reachable(o, Arm::kLeft) && !reachable(o, Arm::kRight)) return;
    if (key < best_key) best_key = key, best = o;
  };
  const ClutterObject& t = inst.objects[target];
  if (argument == "largest_blocking_object") {
    // Too large to grasp, and free to move: only such an object can be pushed away.
    for (ObjectId o : currentBlockingSet())
      if (inst.objects[o].large && state_.isFree(o)) consider(o, -inst.objects[o].radius);
    return best;
  }
  if (argument == "blocking_object_closest_to_target") {
    for (ObjectId o : inst.blockers[target])
      if (onTable(o) && !inst.objects[o].large && state_.isFree(o))
        consider(o, std::hypot(inst.objects[o].x - t.x, inst.objects[o].y - t.y));
    return best;
  }
  if (argument == "blocking_object_closest_to_arms") {
    for (ObjectId o : currentBlockingSet())
      if (!inst.objects[o].large && state_.isFree(o)) consider(o, inst.objects[o].distance_to_arm);
    return best;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::clutter
