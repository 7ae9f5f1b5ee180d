#include "tamp/domains/clutter/clutter_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tamp::domains::clutter {
namespace {

bool contains(const std::vector<ObjectId>& v, ObjectId x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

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
  // Whether b -> o would close a cycle: o must leave before b, so neither would ever be free.
  auto closesCycle = [&](ObjectId b) { return waitsFor(b, o); };
  // The first way whose objects can all become blockers of o: each still on the table (only
  // that can leave it), not the target (it never leaves), and acyclic. When b -> o would close
  // a cycle but b is graspable now (with o in place), the geometry contradicts b's blockers:
  // they are dropped to make room.
  for (const std::vector<ObjectId>& way : obstruction.ways) {
    if (!clearable(way, o)) continue;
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
    learned_.push_back(
        {o, obstruction.ways, static_cast<std::size_t>(&way - obstruction.ways.data()), added});
    learned_blockers_ += added.size();
    for (const auto& [b, before] : dropped) dropped_blockers_ += before.size();
    return true;
  }
  for (std::size_t w = 0; w < obstruction.ways.size(); ++w)
    if (giveWay(o, obstruction.ways, w)) return true;
  int& failures = no_motion_[{o, obstruction.primitive.arm}];
  if (failures >= kNoMotionTries) return false;
  ++failures;
  ++no_motion_noted_;
  return true;
}

bool ClutterKnowledgeBase::onTable(ObjectId o) const {
  return state_.location(o) == Location::kTable;
}

bool ClutterKnowledgeBase::waitsFor(ObjectId a, ObjectId b) const {
  return contains(clutter::blockingSet(*known_, a, [&](ObjectId x) { return onTable(x); }), b);
}

bool ClutterKnowledgeBase::clearable(const std::vector<ObjectId>& way, ObjectId of) const {
  // Each object still on the table (only that can leave it), not the target (it never leaves).
  return !way.empty() && std::all_of(way.begin(), way.end(), [&](ObjectId b) {
    return b != of && b != known_->target && onTable(b);
  });
}

bool ClutterKnowledgeBase::giveWay(ObjectId o, const std::vector<std::vector<ObjectId>>& ways,
                                   std::size_t chosen) {
  const std::vector<ObjectId>& way = ways[chosen];
  if (!clearable(way, o)) return false;
  // Each object of the way that waits for o must wait for it directly, by a choice the KB made
  // among the ways of that object's own query, once per pair.
  std::vector<std::size_t> revised;  // indices in learned_
  for (ObjectId b : way) {
    if (!waitsFor(b, o)) continue;
    const auto it = std::find_if(learned_.begin(), learned_.end(), [&](const LearnedWay& l) {
      return l.object == b && contains(l.added, o);
    });
    if (it == learned_.end() || given_way_.count({b, o})) return false;
    revised.push_back(static_cast<std::size_t>(it - learned_.begin()));
  }
  if (revised.empty()) return false;
  ownRelation();
  ClutterInstance& known = *revised_;
  const std::vector<std::vector<ObjectId>> before = known.blockers;
  auto restore = [&] {
    known.blockers = before;
    return false;
  };
  auto learnWay = [&](ObjectId of, const std::vector<ObjectId>& w) {
    std::vector<ObjectId> added;
    for (ObjectId b : w) {
      // Gone from the table since the query: that part of the way is clear.
      if (!onTable(b) || contains(known.blockers[of], b)) continue;
      if (waitsFor(b, of)) return std::optional<std::vector<ObjectId>>{};
      added.push_back(b);
    }
    known.blockers[of].insert(known.blockers[of].end(), added.begin(), added.end());
    return std::optional<std::vector<ObjectId>>{added};
  };
  // The others' choices are undone, o's way learned, then each takes its first other way that
  // keeps the relation acyclic (o's way is a measurement; theirs was one choice of several).
  for (std::size_t r : revised) {
    auto& blockers = known.blockers[learned_[r].object];
    for (ObjectId b : learned_[r].added)
      blockers.erase(std::remove(blockers.begin(), blockers.end(), b), blockers.end());
  }
  const auto added = learnWay(o, way);
  if (!added) return restore();
  std::vector<std::pair<std::size_t, std::vector<ObjectId>>> alternatives;
  for (std::size_t r : revised) {
    const LearnedWay& l = learned_[r];
    std::optional<std::pair<std::size_t, std::vector<ObjectId>>> found;
    for (std::size_t w = 0; w < l.ways.size() && !found; ++w) {
      const bool possible = std::none_of(l.ways[w].begin(), l.ways[w].end(), [&](ObjectId b) {
        return b == o || b == l.object || b == known_->target;
      });
      if (w == l.chosen || !possible) continue;
      if (auto a = learnWay(l.object, l.ways[w])) found.emplace(w, std::move(*a));
    }
    if (!found) return restore();
    alternatives.push_back(std::move(*found));
  }
  for (std::size_t i = 0; i < revised.size(); ++i) {
    LearnedWay& l = learned_[revised[i]];
    given_way_.insert({l.object, o});
    dropped_blockers_ += l.added.size();
    learned_blockers_ += alternatives[i].second.size();
    l.chosen = alternatives[i].first;
    l.added = std::move(alternatives[i].second);
  }
  learned_.push_back({o, ways, chosen, *added});
  learned_blockers_ += added->size();
  blocking_set_.reset();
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
