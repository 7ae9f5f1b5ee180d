#include "tamp/domains/kitchen/kitchen_state.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tamp::domains::kitchen {
namespace {

// Base poses on the kitchen's floor, m: the start in the middle, the working table and the meal
// table on either side, the dishwasher between them at the back.
constexpr std::array<std::array<double, 2>, kAreas> kAreaPoses{
    {{0.0, 0.0}, {-2.0, 0.0}, {2.0, 0.0}, {0.0, 2.0}}};

bool isDish(const Item& item) {
  return item.kind != ItemKind::kRadish;
}

}  // namespace

const char* toString(Arm arm) {
  return arm == Arm::kLeft ? "left" : "right";
}

const char* toString(Area area) {
  switch (area) {
    case Area::kStart:
      return "start";
    case Area::kWorkingTable:
      return "working_table";
    case Area::kMealTable:
      return "meal_table";
    case Area::kDishwasher:
      return "dishwasher";
  }
  return "?";
}

std::string toString(const Item& item) {
  static const char* const kNames[] = {"cabbage", "radish", "glass"};
  return kNames[static_cast<int>(item.kind)] + std::to_string(item.index + 1);
}

std::string toString(const Place& place) {
  static const char* const kNames[] = {"cabbage_home", "radish_home", "aside",
                                       "staging",      "microwave",   "dishwasher",
                                       "glass_home",   "plate",       "cup"};
  const std::string name = kNames[static_cast<int>(place.kind)];
  if (place.kind == PlaceKind::kStaging || place.kind == PlaceKind::kMicrowave) return name;
  return name + std::to_string(place.index + 1);
}

Area areaOf(PlaceKind kind) {
  switch (kind) {
    case PlaceKind::kDishwasher:
      return Area::kDishwasher;
    case PlaceKind::kGlassHome:
    case PlaceKind::kPlate:
    case PlaceKind::kCup:
      return Area::kMealTable;
    default:
      return Area::kWorkingTable;
  }
}

const char* toString(PrimitiveKind kind) {
  static const char* const kNames[] = {"navigate", "pick", "place", "wash", "cook", "wait"};
  return kNames[static_cast<int>(kind)];
}

const char* Primitive::agent() const {
  switch (kind) {
    case PrimitiveKind::kNavigate:
      return "base";
    case PrimitiveKind::kPick:
    case PrimitiveKind::kPlace:
      return arm == Arm::kLeft ? "left_arm" : "right_arm";
    default:
      return "robot";
  }
}

std::string toString(const Primitive& p) {
  std::string text = toString(p.kind);
  switch (p.kind) {
    case PrimitiveKind::kNavigate:
      return text + " " + toString(p.area);
    case PrimitiveKind::kPick:
      return text + " " + toString(p.arm) + " " + toString(p.item);
    case PrimitiveKind::kPlace:
      return text + " " + toString(p.arm) + " " + toString(p.item) + " " + toString(p.place);
    default:
      return text + " " + toString(p.item);
  }
}

double areaDistance(Area from, Area to) {
  const auto& a = kAreaPoses[static_cast<std::size_t>(from)];
  const auto& b = kAreaPoses[static_cast<std::size_t>(to)];
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

KitchenState::KitchenState(int diners, int radishes, KitchenDurations durations)
    : diners_(diners), radishes_(radishes), durations_(durations) {
  if (diners < 1 || radishes < 0)
    throw std::invalid_argument("kitchen: " + std::to_string(diners) + " diners and " +
                                std::to_string(radishes) +
                                " radishes; expected at least 1 diner and no negative count");
  std::size_t offset = 0;
  for (int k = 0; k < kPlaceKinds; ++k) {
    place_offset_.push_back(offset);
    offset += static_cast<std::size_t>(places(static_cast<PlaceKind>(k)));
  }
  occupant_.assign(offset, std::nullopt);
  place_of_.assign(static_cast<std::size_t>(2 * diners + radishes), std::nullopt);
  washed_.assign(place_of_.size(), false);
  lost_.assign(place_of_.size(), false);
  cooked_.assign(static_cast<std::size_t>(diners), false);
  cook_end_.assign(static_cast<std::size_t>(diners), -1.0);
  const auto put = [&](Item item, Place place) {
    place_of_[slot(item)] = place;
    occupant_[slot(place)] = item;
  };
  for (int i = 0; i < diners; ++i) {
    put({ItemKind::kCabbage, i}, {PlaceKind::kCabbageHome, i});
    put({ItemKind::kGlass, i}, {PlaceKind::kGlassHome, i});
  }
  for (int j = 0; j < radishes; ++j) put({ItemKind::kRadish, j}, {PlaceKind::kRadishHome, j});
  radishes_home_ = radishes;
}

int KitchenState::places(PlaceKind kind) const {
  switch (kind) {
    case PlaceKind::kRadishHome:
    case PlaceKind::kAside:
      return radishes_;
    case PlaceKind::kStaging:
    case PlaceKind::kMicrowave:
      return 1;
    case PlaceKind::kDishwasher:
      return kDishwasherPoses;
    default:
      return diners_;
  }
}

std::size_t KitchenState::slot(const Item& item) const {
  switch (item.kind) {
    case ItemKind::kCabbage:
      return static_cast<std::size_t>(item.index);
    case ItemKind::kGlass:
      return static_cast<std::size_t>(diners_ + item.index);
    case ItemKind::kRadish:
      break;
  }
  return static_cast<std::size_t>(2 * diners_ + item.index);
}

std::size_t KitchenState::slot(const Place& place) const {
  return place_offset_[static_cast<std::size_t>(place.kind)] +
         static_cast<std::size_t>(place.index);
}

std::optional<Arm> KitchenState::holder(const Item& item) const {
  for (const Arm arm : {Arm::kLeft, Arm::kRight})
    if (held(arm) == item) return arm;
  return std::nullopt;
}

std::optional<Place> KitchenState::placeOf(const Item& item) const {
  return place_of_[slot(item)];
}

std::optional<Item> KitchenState::occupant(const Place& place) const {
  return occupant_[slot(place)];
}

bool KitchenState::accepts(const Place& place, const Item& item) const {
  switch (place.kind) {
    case PlaceKind::kCabbageHome:
      return item == Item{ItemKind::kCabbage, place.index};
    case PlaceKind::kRadishHome:
      return item == Item{ItemKind::kRadish, place.index};
    case PlaceKind::kAside:
      return item.kind == ItemKind::kRadish;
    case PlaceKind::kStaging:
    case PlaceKind::kMicrowave:
      return item.kind == ItemKind::kCabbage;
    case PlaceKind::kDishwasher:
      return isDish(item);
    case PlaceKind::kGlassHome:
      return item == Item{ItemKind::kGlass, place.index};
    case PlaceKind::kPlate:
      return item.kind == ItemKind::kCabbage && cooked(item.index);
    case PlaceKind::kCup:
      // Next to its plate's cabbage: the plate is set first.
      return item.kind == ItemKind::kGlass && washed_[slot(item)] &&
             occupant({PlaceKind::kPlate, place.index}).has_value();
  }
  return false;
}

bool KitchenState::possible(const Primitive& p) const {
  const auto inRange = [&](const Item& item) {
    return item.index >= 0 && item.index < count(item.kind);
  };
  if (p.kind != PrimitiveKind::kNavigate && inRange(p.item) && lost(p.item)) return false;
  switch (p.kind) {
    case PrimitiveKind::kNavigate:
      return p.area != base_;
    case PrimitiveKind::kPick: {
      if (!inRange(p.item) || held(p.arm)) return false;
      const auto at = placeOf(p.item);
      if (!at || areaOf(at->kind) != base_) return false;
      // Served is final: nothing is taken off a plate or a cup.
      if (at->kind == PlaceKind::kPlate || at->kind == PlaceKind::kCup) return false;
      return p.item.kind != ItemKind::kCabbage || !cooking(p.item.index);
    }
    case PrimitiveKind::kPlace:
      if (!inRange(p.item) || held(p.arm) != p.item) return false;
      if (p.place.index < 0 || p.place.index >= places(p.place.kind)) return false;
      return areaOf(p.place.kind) == base_ && !occupant(p.place) && accepts(p.place, p.item);
    case PrimitiveKind::kWash: {
      if (!inRange(p.item) || !isDish(p.item) || washed_[slot(p.item)]) return false;
      const auto at = placeOf(p.item);
      return base_ == Area::kDishwasher && at && at->kind == PlaceKind::kDishwasher;
    }
    case PrimitiveKind::kCook: {
      if (!inRange(p.item) || p.item.kind != ItemKind::kCabbage) return false;
      const int c = p.item.index;
      return base_ == Area::kWorkingTable && placeOf(p.item) == Place{PlaceKind::kMicrowave, 0} &&
             washed_[slot(p.item)] && !cooked(c) && !cooking(c);
    }
    case PrimitiveKind::kWait:
      return inRange(p.item) && p.item.kind == ItemKind::kCabbage && cooking(p.item.index);
  }
  return false;
}

double KitchenState::duration(const Primitive& p) const {
  switch (p.kind) {
    case PrimitiveKind::kNavigate:
      return areaDistance(base_, p.area) / durations_.base_speed;
    case PrimitiveKind::kPick:
      return durations_.pick;
    case PrimitiveKind::kPlace:
      return durations_.place;
    case PrimitiveKind::kWash:
      return durations_.wash;
    case PrimitiveKind::kCook:
      return 0.0;  // starting the microwave
    case PrimitiveKind::kWait:
      return std::max(0.0, cook_end_[static_cast<std::size_t>(p.item.index)] - clock_);
  }
  return 0.0;
}

void KitchenState::apply(const Primitive& p) {
  if (!possible(p)) throw std::logic_error("kitchen: " + toString(p) + " is not possible");
  const double took = duration(p);
  switch (p.kind) {
    case PrimitiveKind::kNavigate:
      base_ = p.area;
      break;
    case PrimitiveKind::kPick: {
      const Place at = *placeOf(p.item);
      if (at.kind == PlaceKind::kRadishHome) --radishes_home_;
      occupant_[slot(at)].reset();
      place_of_[slot(p.item)].reset();
      held_[static_cast<int>(p.arm)] = p.item;
      break;
    }
    case PrimitiveKind::kPlace:
      if (p.place.kind == PlaceKind::kRadishHome) ++radishes_home_;
      if (p.place.kind == PlaceKind::kPlate || p.place.kind == PlaceKind::kCup) ++settings_filled_;
      held_[static_cast<int>(p.arm)].reset();
      place_of_[slot(p.item)] = p.place;
      occupant_[slot(p.place)] = p.item;
      break;
    case PrimitiveKind::kWash:
      washed_[slot(p.item)] = true;
      break;
    case PrimitiveKind::kCook:
      cook_end_[static_cast<std::size_t>(p.item.index)] = clock_ + durations_.cook;
      break;
    case PrimitiveKind::kWait:
      cook_end_[static_cast<std::size_t>(p.item.index)] = -1.0;
      cooked_[static_cast<std::size_t>(p.item.index)] = true;
      break;
  }
  clock_ += took;
}

void KitchenState::relocate(const Item& item, const Place& place) {
  const auto at = placeOf(item);
  const auto served = [](const Place& p) {
    return p.kind == PlaceKind::kPlate || p.kind == PlaceKind::kCup;
  };
  if (!at || served(*at) || served(place) || place.index < 0 || place.index >= places(place.kind) ||
      occupant(place) || !accepts(place, item))
    throw std::logic_error("kitchen: " + toString(item) + " cannot be seen on " + toString(place));
  if (at->kind == PlaceKind::kRadishHome) --radishes_home_;
  if (place.kind == PlaceKind::kRadishHome) ++radishes_home_;
  occupant_[slot(*at)].reset();
  place_of_[slot(item)] = place;
  occupant_[slot(place)] = item;
}

void KitchenState::setLost(const Item& item, bool lost) {
  if (lost_[slot(item)] == lost) return;
  lost_[slot(item)] = lost;
  lost_count_ += lost ? 1 : -1;
}

int KitchenState::platesSet() const {
  int set = 0;
  for (int i = 0; i < diners_; ++i)
    set += occupant({PlaceKind::kPlate, i}) && occupant({PlaceKind::kCup, i}) ? 1 : 0;
  return set;
}

bool KitchenState::tableSet() const {
  // Counted as items move (nothing leaves a plate or cup; only radish j takes its home), so the
  // check costs the same at every size: the knowledge base asks it once per graph.
  return !held_[0] && !held_[1] && settings_filled_ == 2 * diners_ && radishes_home_ == radishes_ &&
         lost_count_ == 0;
}

std::vector<std::string> KitchenState::unmetGoal() const {
  std::vector<std::string> unmet;
  for (int i = 0; i < diners_; ++i)
    for (const PlaceKind kind : {PlaceKind::kPlate, PlaceKind::kCup})
      if (!occupant({kind, i})) unmet.push_back(toString(Place{kind, i}) + " not set");
  for (int j = 0; j < radishes_; ++j)
    if (placeOf({ItemKind::kRadish, j}) != Place{PlaceKind::kRadishHome, j})
      unmet.push_back(toString(Item{ItemKind::kRadish, j}) + " not at its initial pose");
  for (const Arm arm : {Arm::kLeft, Arm::kRight})
    if (const auto item = held(arm))
      unmet.push_back(toString(*item) + " in the " + toString(arm) + " hand");
  for (ItemKind kind : {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass})
    for (int i = 0; i < count(kind); ++i)
      if (lost({kind, i})) unmet.push_back(toString(Item{kind, i}) + " lost");
  return unmet;
}

bool KitchenState::consistent() const {
  // Each item once: on the place that names it as occupant, or in exactly one hand.
  for (ItemKind kind : {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass})
    for (int i = 0; i < count(kind); ++i) {
      const Item item{kind, i};
      const auto at = placeOf(item);
      const int hands = (held_[0] == item ? 1 : 0) + (held_[1] == item ? 1 : 0);
      if ((at ? 1 : 0) + hands != 1) return false;
      if (at && occupant(*at) != item) return false;
    }
  for (int k = 0; k < kPlaceKinds; ++k)
    for (int i = 0; i < places(static_cast<PlaceKind>(k)); ++i) {
      const Place place{static_cast<PlaceKind>(k), i};
      const auto item = occupant(place);
      if (!item) continue;
      if (placeOf(*item) != place) return false;
      // What stands on a plate or cup was cooked / washed before it was served.
      if (place.kind == PlaceKind::kPlate && !(cooked(item->index) && washed(*item))) return false;
      if (place.kind == PlaceKind::kCup && !washed(*item)) return false;
      if (place.kind != PlaceKind::kPlate && place.kind != PlaceKind::kCup &&
          !accepts(place, *item))
        return false;
    }
  for (int c = 0; c < diners_; ++c)
    if ((cooked(c) || cooking(c)) && !washed({ItemKind::kCabbage, c})) return false;
  // The counters tableSet() reads agree with the places.
  int home = 0;
  for (int j = 0; j < radishes_; ++j)
    home += placeOf({ItemKind::kRadish, j}) == Place{PlaceKind::kRadishHome, j} ? 1 : 0;
  int filled = 0;
  for (int i = 0; i < diners_; ++i)
    filled += (occupant({PlaceKind::kPlate, i}) ? 1 : 0) + (occupant({PlaceKind::kCup, i}) ? 1 : 0);
  return home == radishes_home_ && filled == settings_filled_;
}

}  // namespace tamp::domains::kitchen
