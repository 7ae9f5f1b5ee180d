#include "tamp/domains/clutter/clutter_state.h"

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

namespace {
Location handOf(Arm arm) {
  return arm == Arm::kLeft ? Location::kLeftHand : Location::kRightHand;
}
Arm otherArm(Arm arm) {
  return arm == Arm::kLeft ? Arm::kRight : Arm::kLeft;
}
}  // namespace

ClutterState::ClutterState(const ClutterInstance& instance)
    : instance_(&instance), location_(instance.objects.size(), Location::kTable) {}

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
    if (location_[b] == Location::kTable) return false;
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
      return location_[p.object] == Location::kTable && !obj.large && !held(p.arm);
    case PrimitiveKind::kPush:
      return location_[p.object] == Location::kTable && obj.large && !held(p.arm);
    case PrimitiveKind::kPlaceInStorage:
      // The storage area is by the right arm (paper 6.1.1).
      return p.arm == Arm::kRight && location_[p.object] == Location::kRightHand;
    case PrimitiveKind::kHandOver:
      return location_[p.object] == handOf(p.arm) && !held(otherArm(p.arm));
    case PrimitiveKind::kLift:
      return location_[p.object] == handOf(p.arm);
  }
  return false;
}

void ClutterState::apply(const Primitive& p) {
  assert(possible(p));
  auto& hand = held_[static_cast<int>(p.arm)];
  switch (p.kind) {
    case PrimitiveKind::kGrasp:
      location_[p.object] = handOf(p.arm);
      hand = p.object;
      break;
    case PrimitiveKind::kPush:
      location_[p.object] = Location::kPushedAside;
      break;
    case PrimitiveKind::kPlaceInStorage:
      location_[p.object] = Location::kStorage;
      hand.reset();
      break;
    case PrimitiveKind::kHandOver:
      location_[p.object] = handOf(otherArm(p.arm));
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
  location_[o] = Location::kTable;
}

std::vector<ObjectId> ClutterState::currentBlockingSet() const {
  return blockingSet(*instance_, instance_->target,
                     [this](ObjectId o) { return location_[o] == Location::kTable; });
}

std::size_t ClutterState::objectsRearranged() const {
  // Off the table in any way: stored, pushed aside, or kept in the other hand (a dual-arm plan
  // may hold a blocker while the free arm grasps the target).
  std::size_t n = 0;
  for (ObjectId o = 0; o < location_.size(); ++o)
    n += o != instance_->target && location_[o] != Location::kTable;
  return n;
}

}  // namespace tamp::domains::clutter
