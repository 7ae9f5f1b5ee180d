#include "tamp/domains/kitchen/kitchen_knowledge_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tamp::domains::kitchen {
namespace {

constexpr double kShoulderOffset = 0.19;  // the PR2's shoulders, m either side of the base's axis

// The configuration a drive is tried in: where the base stands, what each hand holds and where
// every item is (lost or not). What is washed or cooked and the clock are left out.
std::string driveKey(const KitchenState& s) {
  std::string key(1, static_cast<char>('0' + static_cast<int>(s.base())));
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

// The configuration a pick from or place on `place` is tried in, as far as the arm's way there
// can tell: the place, and what stands on each place in its approach (lost or not;
// KitchenLayout::inApproachTo). What the hands hold and what stands elsewhere do not change it,
// and it is made from its area's base pose wherever the base is now (possible() asks the base
// there): a problem written at another area says what fails once the base is back.
std::string approachKey(const KitchenLayout& layout, const KitchenState& s, const Place& place) {
  std::string key = "-" + toString(place);
  forEachPlace(s, [&](const Place& q) {
    if (!layout.inApproachTo(q, place)) return;
    const auto item = s.occupant(q);
    key += item && s.lost(*item) ? '!' : '|';
    if (item) key += toString(*item);
  });
  return key;
}

// The place a pick or place is made at: the picked item's place, or the place put on.
std::optional<Place> placeOf(const KitchenState& s, const Primitive& p) {
  if (p.kind == PrimitiveKind::kPick) return s.placeOf(p.item);
  if (p.kind == PrimitiveKind::kPlace) return p.place;
  return std::nullopt;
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

std::optional<std::string> KitchenKnowledgeBase::configurationKey(const KitchenState& s,
                                                                  const Primitive& p) const {
  if (p.kind == PrimitiveKind::kNavigate) return driveKey(s);
  const auto at = placeOf(s, p);
  if (!at) return std::nullopt;
  return approachKey(layout_, s, *at);
}

bool KitchenKnowledgeBase::countFailure(const KitchenState& from, const Primitive& p) {
  const auto configuration = configurationKey(from, p);
  if (!configuration || knownInfeasible(from, p)) return false;
  if (!failed_executions_.failed(*configuration + '#' + toString(p))) return true;
  infeasible_[*configuration].push_back(p);
  ++learned_;
  if (const auto at = placeOf(from, p)) {
    // Without motion in kTries configurations of its approach: taken to have none in any (each
    // new one would cost the loops kTries more failures, a search free to reach them all).
    auto& seen = approach_configurations_[std::string(toString(p.arm)) + toString(*at)];
    if (std::find(seen.begin(), seen.end(), *configuration) == seen.end())
      seen.push_back(*configuration);
    if (seen.size() >= static_cast<std::size_t>(ExecutionFailures::kTries) && !anywhere(p.arm, *at))
      anywhere_.push_back({p.arm, *at});
  }
  return true;
}

bool KitchenKnowledgeBase::anywhere(Arm arm, const Place& place) const {
  return std::find(anywhere_.begin(), anywhere_.end(), std::pair{arm, place}) != anywhere_.end();
}

bool KitchenKnowledgeBase::knownInfeasible(const KitchenState& state, const Primitive& p) const {
  if (infeasible_.empty()) return false;
  if (const auto at = placeOf(state, p); at && anywhere(p.arm, *at)) return true;
  const auto key = configurationKey(state, p);
  if (!key) return false;
  const auto known = infeasible_.find(*key);
  return known != infeasible_.end() &&
         std::find(known->second.begin(), known->second.end(), p) != known->second.end();
}

KitchenLearned KitchenKnowledgeBase::learnedNow() const {
  KitchenLearned now;
  if (infeasible_.empty()) return now;
  if (const auto known = infeasible_.find(driveKey(state_)); known != infeasible_.end())
    for (const Primitive& p : known->second)
      if (p.kind == PrimitiveKind::kNavigate) now.no_route.push_back(p.area);
  const auto add = [&](Arm arm, const Place& place, bool everywhere) {
    for (const KitchenLearned::NoMotion& m : now.no_motion)
      if (m.arm == arm && m.place == place) return;
    now.no_motion.push_back({arm, place, everywhere});
  };
  for (const auto& [arm, place] : anywhere_) add(arm, place, true);
  forEachPlace(state_, [&](const Place& place) {
    const auto known = infeasible_.find(approachKey(layout_, state_, place));
    if (known == infeasible_.end()) return;
    for (const Primitive& p : known->second) add(p.arm, place, false);
  });
  return now;
}

}  // namespace tamp::domains::kitchen
