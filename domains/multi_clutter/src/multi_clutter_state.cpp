#include "tamp/domains/multi_clutter/multi_clutter_state.h"

#include <cassert>

namespace tamp::domains::multi_clutter {

const char* toString(Location::Kind kind) {
  switch (kind) {
    case Location::Kind::kTable:
      return "table";
    case Location::Kind::kHand:
      return "hand";
    case Location::Kind::kSafeSpace:
      return "safe_space";
    case Location::Kind::kRetrieved:
      return "retrieved";
  }
  return "?";
}

const char* toString(Primitive::Kind kind) {
  switch (kind) {
    case Primitive::Kind::kGrasp:
      return "grasp";
    case Primitive::Kind::kStore:
      return "store";
    case Primitive::Kind::kRetrieve:
      return "retrieve";
  }
  return "?";
}

MultiClutterState::MultiClutterState(const MultiClutterInstance& instance)
    : instance_(&instance),
      locations_(instance.numObjects()),
      held_(instance.numRobots(), std::nullopt) {}

MultiClutterState MultiClutterState::over(const MultiClutterInstance& instance) const {
  MultiClutterState out = *this;
  out.instance_ = &instance;
  return out;
}

bool MultiClutterState::isFree(RobotId r, ObjectId o) const {
  const auto& obstacles = instance_->obstacles(r, o);
  if (!obstacles) return false;
  for (ObjectId b : *obstacles)
    if (onTable(b)) return false;
  return true;
}

bool MultiClutterState::possible(const Primitive& p) const {
  if (p.robot >= held_.size() || p.object >= locations_.size()) return false;
  const Location at = locations_[p.object];
  switch (p.kind) {
    case Primitive::Kind::kGrasp:
      return !held_[p.robot] && at.kind == Location::Kind::kTable &&
             instance_->reachable(p.robot, p.object);
    case Primitive::Kind::kStore:
      return held_[p.robot] == p.object && !instance_->isTarget(p.object);
    case Primitive::Kind::kRetrieve:
      return held_[p.robot] == p.object && instance_->isTarget(p.object);
  }
  return false;
}

bool MultiClutterState::applicable(const Primitive& p) const {
  if (!possible(p)) return false;
  return p.kind != Primitive::Kind::kGrasp || isFree(p.robot, p.object);
}

void MultiClutterState::apply(const Primitive& p) {
  assert(possible(p));
  switch (p.kind) {
    case Primitive::Kind::kGrasp:
      locations_[p.object] = {Location::Kind::kHand, p.robot};
      held_[p.robot] = p.object;
      break;
    case Primitive::Kind::kStore:
      locations_[p.object] = {Location::Kind::kSafeSpace, p.robot};
      held_[p.robot].reset();
      break;
    case Primitive::Kind::kRetrieve:
      locations_[p.object] = {Location::Kind::kRetrieved, p.robot};
      held_[p.robot].reset();
      break;
  }
}

std::size_t MultiClutterState::objectsRearranged() const {
  std::size_t n = 0;
  for (ObjectId o = 0; o < locations_.size(); ++o)
    if (!instance_->isTarget(o) && !onTable(o)) ++n;
  return n;
}

std::size_t MultiClutterState::rearrangedBy(RobotId r) const {
  std::size_t n = 0;
  for (ObjectId o = 0; o < locations_.size(); ++o) {
    const Location& l = locations_[o];
    if (!instance_->isTarget(o) && l.kind != Location::Kind::kTable && l.robot == r) ++n;
  }
  return n;
}

bool MultiClutterState::allTargetsGrasped() const {
  for (ObjectId t : instance_->scene().targets)
    if (onTable(t)) return false;
  return true;
}

}  // namespace tamp::domains::multi_clutter
