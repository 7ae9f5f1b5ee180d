#include "tamp/domains/kitchen/kitchen_layout.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace tamp::domains::kitchen {
namespace {

constexpr double kReachAcross = 0.1;  // each arm reaches this far past the middle
constexpr double kRowHalfWidth = 0.3;

}  // namespace

KitchenLayout::KitchenLayout(int diners, int radishes, std::uint64_t seed)
    : diners_(diners), radishes_(radishes), seed_(seed) {
  if (diners < 1 || radishes < 0)
    throw std::invalid_argument("kitchen: " + std::to_string(diners) + " diners and " +
                                std::to_string(radishes) +
                                " radishes; expected at least 1 diner and no negative count");
  cabbage_y_.assign(static_cast<std::size_t>(diners), 0.0);
  glass_y_.assign(static_cast<std::size_t>(diners), 0.0);
  radish_y_.assign(static_cast<std::size_t>(radishes), 0.0);
  in_front_.assign(static_cast<std::size_t>(diners), std::nullopt);
  obstructs_.assign(static_cast<std::size_t>(radishes), {});
}

KitchenLayout KitchenLayout::paper() {
  KitchenLayout l(2, 2, 0);
  // Both cabbages on the right half of the working table (the paper's right arm did most of the
  // work), the glasses one on each side of the meal table.
  l.cabbage_y_ = {-0.25, -0.05};
  l.glass_y_ = {-0.2, 0.2};
  l.radish_y_ = l.cabbage_y_;
  for (int i = 0; i < 2; ++i) {
    l.in_front_[static_cast<std::size_t>(i)] = i;
    l.obstructs_[static_cast<std::size_t>(i)] = {i};
  }
  return l;
}

KitchenLayout KitchenLayout::generate(int diners, int radishes, std::uint64_t seed) {
  if (diners == 2 && radishes == 2) {
    KitchenLayout l = paper();
    l.seed_ = seed;
    return l;
  }
  KitchenLayout l(diners, radishes, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> across(-kRowHalfWidth, kRowHalfWidth);
  for (double& y : l.cabbage_y_) y = across(rng);
  for (double& y : l.glass_y_) y = across(rng);
  // The row: cabbages by offset; neighbours in it can share a radish.
  std::vector<int> row(static_cast<std::size_t>(diners));
  std::iota(row.begin(), row.end(), 0);
  std::sort(row.begin(), row.end(), [&](int a, int b) {
    return l.cabbage_y_[static_cast<std::size_t>(a)] < l.cabbage_y_[static_cast<std::size_t>(b)];
  });
  std::vector<int> uncovered = row;  // positions in the row, kept sorted
  for (int j = 0; j < radishes; ++j) {
    auto& mine = l.obstructs_[static_cast<std::size_t>(j)];
    if (uncovered.empty()) {
      l.radish_y_[static_cast<std::size_t>(j)] = across(rng);
      continue;
    }
    const std::size_t pick =
        std::uniform_int_distribution<std::size_t>(0, uncovered.size() - 1)(rng);
    const int cabbage = uncovered[pick];
    mine.push_back(cabbage);
    const auto at = std::find(row.begin(), row.end(), cabbage) - row.begin();
    const bool pair = std::bernoulli_distribution(0.5)(rng);
    if (pair && at + 1 < static_cast<long>(row.size())) {
      const int next = row[static_cast<std::size_t>(at + 1)];
      if (!l.in_front_[static_cast<std::size_t>(next)]) mine.push_back(next);
    }
    double y = 0.0;
    for (int c : mine) {
      l.in_front_[static_cast<std::size_t>(c)] = j;
      y += l.cabbage_y_[static_cast<std::size_t>(c)];
      uncovered.erase(std::find(uncovered.begin(), uncovered.end(), c));
    }
    l.radish_y_[static_cast<std::size_t>(j)] = y / static_cast<double>(mine.size());
  }
  return l;
}

double KitchenLayout::offset(const Place& place) const {
  const auto i = static_cast<std::size_t>(place.index);
  switch (place.kind) {
    case PlaceKind::kCabbageHome:
      return cabbage_y_[i];
    case PlaceKind::kRadishHome:
    case PlaceKind::kAside:  // behind the radish's initial pose, on the same side
      return radish_y_[i];
    case PlaceKind::kGlassHome:
      return glass_y_[i];
    case PlaceKind::kDishwasher:
      return place.index == 0 ? -0.05 : 0.05;
    default:  // staging, microwave, plates and cups: in the middle
      return 0.0;
  }
}

bool KitchenLayout::reaches(Arm arm, const Place& place) const {
  const double y = offset(place);
  return arm == Arm::kLeft ? y >= -kReachAcross : y <= kReachAcross;
}

bool geometricallyFeasible(const KitchenLayout& layout, const KitchenState& state,
                           const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::kPick: {
      const auto at = state.placeOf(p.item);
      if (!at || !layout.reaches(p.arm, *at)) return false;
      if (p.item.kind != ItemKind::kCabbage || at->kind != PlaceKind::kCabbageHome) return true;
      const auto radish = layout.radishInFront(p.item.index);
      return !radish ||
             state.placeOf({ItemKind::kRadish, *radish}) != Place{PlaceKind::kRadishHome, *radish};
    }
    case PrimitiveKind::kPlace:
      return layout.reaches(p.arm, p.place);
    default:
      return true;
  }
}

}  // namespace tamp::domains::kitchen
