#pragma once
// The properties the paper's meal preparation asks for, checked on a kitchen run after every
// execution (KitchenRunConfig::after_execution) and at its end: nothing lost or dropped, each
// cabbage washed before cooked before served, each glass washed before placed, every radish back
// at its initial pose, the table set for every diner. Shared by the symbolic and geometric tests.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "tamp/domains/kitchen/kitchen_runs.h"

namespace tamp::domains::kitchen {

class MealChecker {
 public:
  explicit MealChecker(KitchenRunConfig& config) {
    config.after_execution = [this](const KitchenWorld& w, const Primitive& p) { check(w, p); };
  }
  void check(const KitchenWorld& world, const Primitive& p) {
    const KitchenState& s = world.state();
    ++steps_;
    if (!s.consistent()) ADD_FAILURE() << "inconsistent after " << toString(p);
    const std::string item = toString(p.item);
    if (p.kind == PrimitiveKind::kWash) washed_[item] = steps_;
    if (p.kind == PrimitiveKind::kWait) cooked_[item] = steps_;
    if (p.kind == PrimitiveKind::kCook) cook_started_[item] = steps_;
    if (p.item.kind == ItemKind::kRadish && p.kind == PrimitiveKind::kPlace)
      ++radish_places_[p.item.index];
    if (p.item.kind == ItemKind::kRadish && p.kind == PrimitiveKind::kPick)
      ++radish_picks_[p.item.index];
    if (p.kind == PrimitiveKind::kPlace &&
        (p.place.kind == PlaceKind::kPlate || p.place.kind == PlaceKind::kCup)) {
      served_[item] = steps_;
      const bool cabbage = p.item.kind == ItemKind::kCabbage;
      if (!washed_.count(item) || (cabbage && !cooked_.count(item)))
        ADD_FAILURE() << item << " served before it was washed" << (cabbage ? " and cooked" : "");
      if (cabbage && washed_[item] > cooked_[item]) ADD_FAILURE() << item << " cooked unwashed";
    }
  }
  /// The final checks: the table set for every diner, every radish home, each served item's order.
  void finish(const KitchenState& s) const {
    EXPECT_TRUE(s.tableSet());
    EXPECT_EQ(s.platesSet(), s.diners());
    EXPECT_EQ(served_.size(), static_cast<std::size_t>(2 * s.diners()));
    for (int j = 0; j < s.radishes(); ++j)
      EXPECT_EQ(s.placeOf({ItemKind::kRadish, j}), (Place{PlaceKind::kRadishHome, j}))
          << "radish " << j + 1 << " not at its initial pose";
    for (const auto& [item, step] : served_) {
      ASSERT_TRUE(washed_.count(item)) << item;
      EXPECT_LT(washed_.at(item), step) << item;
      if (item.rfind("cabbage", 0) == 0) {
        ASSERT_TRUE(cooked_.count(item)) << item;
        EXPECT_LT(washed_.at(item), cooked_.at(item)) << item;
        EXPECT_LT(cooked_.at(item), step) << item;
      }
    }
  }
  /// The glass was washed while the cabbage cooked (between cook and wait).
  bool washedWhileCooking(const std::string& glass, const std::string& cabbage) const {
    return washed_.count(glass) && cook_started_.count(cabbage) && cooked_.count(cabbage) &&
           cook_started_.at(cabbage) < washed_.at(glass) && washed_.at(glass) < cooked_.at(cabbage);
  }
  /// Places of radish j: 0 when it never moved, 2 when it went aside and back.
  int radishPlaces(int j) const { return countOf(radish_places_, j); }
  /// Picks of radish j: it left its initial pose that often (and ended there: finish()).
  int radishPicks(int j) const { return countOf(radish_picks_, j); }

 private:
  int steps_ = 0;
  std::map<std::string, int> washed_, cooked_, served_, cook_started_;
  std::map<int, int> radish_places_, radish_picks_;
  static int countOf(const std::map<int, int>& counts, int j) {
    const auto it = counts.find(j);
    return it == counts.end() ? 0 : it->second;
  }
};

}  // namespace tamp::domains::kitchen
