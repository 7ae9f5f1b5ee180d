#include "tamp/domains/clutter/clutter_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tamp::domains::clutter {

ClutterKnowledgeBase::ClutterKnowledgeBase(const ClutterInstance& instance)
    : known_(instance), state_(known_) {
  history_.push_back(0);
  initial_blocking_set_size_ = state_.currentBlockingSet().size();
}

std::uint64_t ClutterKnowledgeBase::perceive(const ClutterState& reading) {
  ClutterState seen = reading.over(known_);
  if (!(seen == state_)) {
    state_ = std::move(seen);
    history_.push_back(history_.size());
    no_motion_.clear();  // the robot or the objects around moved
  }
  return configuration();
}

bool ClutterKnowledgeBase::learn(const MotionObstruction& obstruction) {
  const ObjectId o = obstruction.primitive.object;
  auto onTable = [&](ObjectId b) { return state_.location(b) == Location::kTable; };
  // The first way whose objects can all become blockers of o: each still on the table (only
  // that can leave it), not the target (it never leaves), and no edge b -> o closing a cycle
  // (o must leave before b), which would leave neither ever free.
  for (const std::vector<ObjectId>& way : obstruction.ways) {
    auto& blockers = known_.blockers[o];
    std::vector<ObjectId> added;
    bool possible = !way.empty();
    for (ObjectId b : way) {
      if (b == o || b == known_.target || !onTable(b)) {
        possible = false;
        break;
      }
      if (std::find(blockers.begin(), blockers.end(), b) != blockers.end()) continue;
      const std::vector<ObjectId> before_b = blockingSet(known_, b, onTable);
      if (std::find(before_b.begin(), before_b.end(), o) != before_b.end()) {
        possible = false;
        break;
      }
      added.push_back(b);
    }
    if (!possible || added.empty()) continue;
    blockers.insert(blockers.end(), added.begin(), added.end());
    learned_blockers_ += added.size();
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

std::optional<Arm> ClutterKnowledgeBase::armFor(const ClutterState& state, ObjectId o) const {
  const Arm closest = known_.objects[o].closest_arm;
  const Arm other = closest == Arm::kLeft ? Arm::kRight : Arm::kLeft;
  for (Arm arm : {closest, other})
    if (!state.held(arm) && reachable(o, arm)) return arm;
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
    for (ObjectId o : state_.currentBlockingSet())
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
    for (ObjectId o : state_.currentBlockingSet())
      if (!inst.objects[o].large && state_.isFree(o)) consider(o, inst.objects[o].distance_to_arm);
    return best;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::clutter
