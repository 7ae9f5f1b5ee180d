#include "tamp/domains/clutter/clutter_state.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace tamp::domains::clutter {

const char* toString(Location location) {
  switch (location) {
    case Location::kTable:
      return "table";
    case Location::kStorage:
      return "storage";
    case Location::kPushedAside:
      return "pushed_aside";
    case Location::kLeftHand:
      return "left_hand";
    case Location::kRightHand:
      return "right_hand";
  }
  return "?";
}

const char* toString(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kGrasp:
      return "grasp";
    case PrimitiveKind::kPush:
      return "push";
    case PrimitiveKind::kPlaceInStorage:
      return "place_in_storage";
    case PrimitiveKind::kHandOver:
      return "hand_over";
    case PrimitiveKind::kLift:
      return "lift";
  }
  return "?";
}

ClutterState::ClutterState(const ClutterInstance& instance) : instance_(&instance) {}

Location ClutterState::location(ObjectId o) const {
  assert(o < instance_->objects.size());
  const auto it = std::lower_bound(off_table_.begin(), off_table_.end(), o,
                                   [](const auto& entry, ObjectId id) { return entry.first < id; });
  return it != off_table_.end() && it->first == o ? it->second : Location::kTable;
}

void ClutterState::setLocation(ObjectId o, Location location) {
  const auto it = std::lower_bound(off_table_.begin(), off_table_.end(), o,
                                   [](const auto& entry, ObjectId id) { return entry.first < id; });
  const bool present = it != off_table_.end() && it->first == o;
  if (location == Location::kTable) {
    if (present) off_table_.erase(it);
  } else if (present) {
    it->second = location;
  } else {
    off_table_.insert(it, {o, location});
  }
}

std::vector<ObjectId> ClutterState::changedSince(const ClutterState& other) const {
  // A merge of the two sorted off-table lists: what was moved, not the table's size.
  std::vector<ObjectId> changed;
  auto a = off_table_.begin(), b = other.off_table_.begin();
  while (a != off_table_.end() || b != other.off_table_.end()) {
    if (b == other.off_table_.end() || (a != off_table_.end() && a->first < b->first)) {
      changed.push_back((a++)->first);
    } else if (a == off_table_.end() || b->first < a->first) {
      changed.push_back((b++)->first);
    } else {
      if (a->second != b->second) changed.push_back(a->first);
      ++a, ++b;
    }
  }
  return changed;
}

std::vector<Location> ClutterState::locations() const {
  std::vector<Location> all(instance_->objects.size(), Location::kTable);
  for (const auto& [o, location] : off_table_) all[o] = location;
  return all;
}

ClutterState ClutterState::over(const ClutterInstance& instance) const {
  if (instance.objects.size() != instance_->objects.size())
    throw std::invalid_argument("clutter state: the instance has " +
                                std::to_string(instance.objects.size()) + " objects, expected " +
                                std::to_string(instance_->objects.size()));
  ClutterState out = *this;
  out.instance_ = &instance;
  return out;
}

bool ClutterState::isFree(ObjectId o) const {
  for (ObjectId b : instance_->blockers[o])
    if (location(b) == Location::kTable) return false;
  return true;
}

bool ClutterState::applicable(const Primitive& p) const {
  const bool needs_free = p.kind == PrimitiveKind::kGrasp || p.kind == PrimitiveKind::kPush;
  return possible(p) && (!needs_free || isFree(p.object));
}

bool ClutterState::possible(const Primitive& p) const {
  const ClutterObject& obj = instance_->objects[p.object];
  switch (p.kind) {
    case PrimitiveKind::kGrasp:
      return location(p.object) == Location::kTable && !obj.large && !held(p.arm);
    case PrimitiveKind::kPush:
      return location(p.object) == Location::kTable && obj.large && !held(p.arm);
    case PrimitiveKind::kPlaceInStorage:
      // The storage area is by the right arm (paper 6.1.1).
      return p.arm == Arm::kRight && location(p.object) == Location::kRightHand;
    case PrimitiveKind::kHandOver:
      return location(p.object) == handOf(p.arm) && !held(otherArm(p.arm));
    case PrimitiveKind::kLift:
      return location(p.object) == handOf(p.arm);
  }
  return false;
}

void ClutterState::apply(const Primitive& p) {
  assert(possible(p));
  auto& hand = held_[static_cast<int>(p.arm)];
  switch (p.kind) {
    case PrimitiveKind::kGrasp:
      setLocation(p.object, handOf(p.arm));
      hand = p.object;
      break;
    case PrimitiveKind::kPush:
      setLocation(p.object, Location::kPushedAside);
      break;
    case PrimitiveKind::kPlaceInStorage:
      setLocation(p.object, Location::kStorage);
      hand.reset();
      break;
    case PrimitiveKind::kHandOver:
      setLocation(p.object, handOf(otherArm(p.arm)));
      hand.reset();
      held_[static_cast<int>(otherArm(p.arm))] = p.object;
      break;
    case PrimitiveKind::kLift:
      break;
  }
}

void ClutterState::putOnTable(ObjectId o) {
  for (auto& hand : held_)
    if (hand == o) hand.reset();
  setLocation(o, Location::kTable);
}

std::vector<ObjectId> ClutterState::currentBlockingSet() const {
  return blockingSet(*instance_, instance_->target,
                     [this](ObjectId o) { return location(o) == Location::kTable; });
}

std::size_t ClutterState::objectsRearranged() const {
  // Off the table in any way: stored, pushed aside, or kept in the other hand (a dual-arm plan
  // may hold a blocker while the free arm grasps the target).
  return off_table_.size() - (location(instance_->target) != Location::kTable ? 1 : 0);
}

}  // namespace tamp::domains::clutter
