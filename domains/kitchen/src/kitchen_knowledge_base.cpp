#include "tamp/domains/kitchen/kitchen_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tamp::domains::kitchen {
namespace {

constexpr double kShoulderOffset = 0.19;  // the PR2's shoulders, m either side of the base's axis

// The configuration `p` is tried in: what each hand holds and where every item is (lost or
// not), and for a drive where the base stands. A pick or place is made from its area's base pose
// (possible() asks the base there), so the base adds nothing to it; leaving it out lets a problem
// written at another area say what fails once the base is back. What is washed or cooked and the
// clock are left out.
std::string configurationKey(const KitchenState& s, const Primitive& p) {
  std::string key(1, p.kind == PrimitiveKind::kNavigate
                         ? static_cast<char>('0' + static_cast<int>(s.base()))
                         : '-');
  const auto add = [&](const Item& item) {
    key += static_cast<char>('a' + static_cast<int>(item.kind));
    key += std::to_string(item.index);
  };
  for (const Arm arm : {Arm::kLeft, Arm::kRight}) {
    key += '|';
    if (const auto item = s.held(arm)) add(*item);
  }
  for (ItemKind kind : {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass})
    for (int i = 0; i < s.count(kind); ++i) {
      const auto at = s.placeOf({kind, i});
      key += s.lost({kind, i}) ? '!' : '|';
      if (at)
        key += static_cast<char>('A' + static_cast<int>(at->kind)) + std::to_string(at->index);
    }
  return key;
}

}  // namespace

KitchenKnowledgeBase::KitchenKnowledgeBase(const KitchenLayout& layout, const KitchenState& start)
    : layout_(layout), state_(start) {}

std::uint64_t KitchenKnowledgeBase::perceive(const KitchenState& reading) {
  state_ = reading;
  return ++configurations_;
}

std::optional<int> KitchenKnowledgeBase::obstructingRadish(int cabbage) const {
  const auto radish = layout_.radishInFront(cabbage);
  if (!radish) return std::nullopt;
  if (state_.placeOf({ItemKind::kRadish, *radish}) != Place{PlaceKind::kRadishHome, *radish})
    return std::nullopt;
  return radish;
}

std::optional<Arm> bestArm(const KitchenLayout& layout, const Place& place,
                           const std::optional<Item> (&held)[2]) {
  const double y = layout.offset(place);
  std::optional<Arm> best;
  double best_distance = 0.0;
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    if (held[static_cast<int>(arm)] || !layout.reaches(arm, place)) continue;
    const double shoulder = arm == Arm::kLeft ? kShoulderOffset : -kShoulderOffset;
    const double distance = std::abs(y - shoulder);
    if (!best || distance < best_distance) {
      best = arm;
      best_distance = distance;
    }
  }
  return best;
}

std::optional<Arm> bestArm(const KitchenLayout& layout, const KitchenState& state,
                           const Item& item) {
  const auto at = state.placeOf(item);
  if (!at) return std::nullopt;
  const std::optional<Item> held[2] = {state.held(Arm::kLeft), state.held(Arm::kRight)};
  return bestArm(layout, *at, held);
}

std::optional<Place> KitchenKnowledgeBase::freeDishwasherPose() const {
  for (int i = 0; i < kDishwasherPoses; ++i)
    if (!state_.occupant({PlaceKind::kDishwasher, i})) return Place{PlaceKind::kDishwasher, i};
  return std::nullopt;
}

Serving& KitchenKnowledgeBase::beginServing() {
  if (serving_) return *serving_;
  const auto at = [&](ItemKind kind, int i, PlaceKind home) {
    return state_.placeOf({kind, i}) == Place{home, i};
  };
  while (next_cabbage_ < state_.diners() &&
         !at(ItemKind::kCabbage, next_cabbage_, PlaceKind::kCabbageHome))
    ++next_cabbage_;
  while (next_glass_ < state_.diners() && !at(ItemKind::kGlass, next_glass_, PlaceKind::kGlassHome))
    ++next_glass_;
  while (next_plate_ < state_.diners() && state_.occupant({PlaceKind::kPlate, next_plate_}))
    ++next_plate_;
  serving_ = Serving{next_cabbage_, next_glass_, next_plate_};
  return *serving_;
}

bool KitchenKnowledgeBase::learn(const KitchenObstruction& obstruction) {
  return obstruction.queried_in && countFailure(*obstruction.queried_in, obstruction.primitive);
}

void KitchenKnowledgeBase::executionFailed(const KitchenState& before, const Primitive& p) {
  countFailure(before, p);
}

bool KitchenKnowledgeBase::countFailure(const KitchenState& from, const Primitive& p) {
  if (knownInfeasible(from, p)) return false;
  const std::string configuration = configurationKey(from, p);
  if (!failed_executions_.failed(configuration + '#' + toString(p))) return true;
  infeasible_[configuration].push_back(p);
  ++learned_;
  return true;
}

bool KitchenKnowledgeBase::knownInfeasible(const KitchenState& state, const Primitive& p) const {
  if (infeasible_.empty()) return false;
  const auto known = infeasible_.find(configurationKey(state, p));
  return known != infeasible_.end() &&
         std::find(known->second.begin(), known->second.end(), p) != known->second.end();
}

std::vector<Primitive> KitchenKnowledgeBase::infeasibleNow() const {
  std::vector<Primitive> now;
  if (infeasible_.empty()) return now;
  Primitive drive, arm;
  drive.kind = PrimitiveKind::kNavigate;
  arm.kind = PrimitiveKind::kPick;
  for (const Primitive& p : {drive, arm})
    if (const auto known = infeasible_.find(configurationKey(state_, p));
        known != infeasible_.end())
      now.insert(now.end(), known->second.begin(), known->second.end());
  return now;
}

}  // namespace tamp::domains::kitchen
