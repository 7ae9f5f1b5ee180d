#include "tamp/domains/clutter/clutter_knowledge_base.h"

#include <cmath>
#include <limits>

namespace tamp::domains::clutter {

ClutterKnowledgeBase::ClutterKnowledgeBase(const ClutterInstance& instance) : state_(instance) {
  history_.push_back(0);
  initial_blocking_set_size_ = state_.currentBlockingSet().size();
}

std::uint64_t ClutterKnowledgeBase::perceive(const ClutterState& reading) {
  if (!(reading == state_)) {
    state_ = reading;
    history_.push_back(history_.size());
  }
  return configuration();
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
