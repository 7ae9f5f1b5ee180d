// The folded kitchen graph (domains/kitchen/kitchen_folded.graph.yaml, docs/kitchen.md) on the
// symbolic world: it sets the paper's table and larger ones with every property the unfolded
// graph's runs are checked for (MealChecker: nothing lost, washed before cooked before served,
// each glass washed before placed, every radish home, the table set), moves each radish with its
// one sub-sequence (one graph per move), and takes the glass first where the cabbage is blocked.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "kitchen_meal_checker.h"
#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_runs.h"
#include "tamp/idan/graph_spec_loader.h"

namespace tamp::domains::kitchen {
namespace {

KitchenRunConfig foldedConfig(int diners, std::uint64_t seed) {
  KitchenRunConfig c;
  c.diners = diners;
  c.seed = seed;
  c.time_limit_s = 30.0;
  c.graph_spec = foldedKitchenGraphSpec();
  return c;
}

// The step (execution count) at which each item was first picked, beside the MealChecker.
class FirstPicks {
 public:
  explicit FirstPicks(KitchenRunConfig& config) : next_(std::move(config.after_execution)) {
    config.after_execution = [this](const KitchenWorld& w, const Primitive& p) {
      next_(w, p);
      ++steps_;
      if (p.kind == PrimitiveKind::kPick) first_.try_emplace(toString(p.item), steps_);
    };
  }
  int of(const std::string& item) const {
    const auto it = first_.find(item);
    return it == first_.end() ? -1 : it->second;
  }

 private:
  KitchenExecutionObserver next_;
  int steps_ = 0;
  std::map<std::string, int> first_;
};

TEST(KitchenFolded, TheGraphLoadsWithOneRadishSubSequence) {
  const auto graph = idan::loadGraphSpec(foldedKitchenGraphSpec());
  EXPECT_EQ(graph->name(), "kitchen_folded");
  int radish_arcs = 0;
  for (idan::ArcId a = 0; a < graph->numArcs(); ++a)
    for (const auto& action : graph->arc(a).actions)
      for (const auto& arg : action.arguments)
        if (arg.rfind("radish", 0) == 0 || arg == "blocking_radish") ++radish_arcs;
  EXPECT_EQ(radish_arcs, 2) << "one pick and one place of a radish in the whole graph";
}

TEST(KitchenFolded, SetsThePapersTableForTwo) {
  KitchenRunConfig c = foldedConfig(2, 1);
  MealChecker checker(c);
  FirstPicks picks(c);
  KitchenState final_state(1, 0);
  const KitchenRun run = runKitchenIdan(c, &final_state);
  ASSERT_EQ(run.record.status, RunStatus::kSolved);
  checker.finish(final_state);
  EXPECT_EQ(run.record.planner_options.at("graph"), "kitchen_folded");
  // Both cabbages are behind a radish: per serving one graph moves it aside, one picks and
  // stages the cabbage and puts the radish back (its graph ends with that move), one finishes.
  EXPECT_EQ(run.cabbages_behind_radish, 2);
  EXPECT_EQ(run.record.depth, 6u);
  for (int j = 0; j < 2; ++j) EXPECT_EQ(checker.radishPlaces(j), 2) << "radish " << j + 1;
  // The cabbage is blocked when its serving starts, so the glass's sequence goes first; the
  // glass is still washed while the cabbage cooks.
  for (const std::string i : {"1", "2"}) {
    EXPECT_LT(picks.of("glass" + i), picks.of("cabbage" + i)) << i;
    EXPECT_LT(picks.of("glass" + i), picks.of("radish" + i)) << i;
    EXPECT_TRUE(checker.washedWhileCooking("glass" + i, "cabbage" + i)) << i;
  }
  EXPECT_EQ(run.non_geometric_executions, 8u) << "per serving: two washes, cook, wait";
}

TEST(KitchenFolded, SetsLargerTablesOnSeededLayoutsWithOneGraphPerRadishMove) {
  for (const auto& [diners, seed] :
       std::vector<std::pair<int, std::uint64_t>>{{8, 1}, {8, 4}, {13, 2}, {32, 3}}) {
    KitchenRunConfig c = foldedConfig(diners, seed);
    MealChecker checker(c);
    KitchenState final_state(1, 0);
    const KitchenRun run = runKitchenIdan(c, &final_state);
    ASSERT_EQ(run.record.status, RunStatus::kSolved) << diners << " diners, seed " << seed;
    checker.finish(final_state);
    const KitchenLayout layout = makeKitchenLayout(c);
    int moves = 0;
    for (int j = 0; j < layout.radishes(); ++j) {
      const int expected = 2 * static_cast<int>(layout.obstructs(j).size());
      EXPECT_EQ(checker.radishPlaces(j), expected) << "radish " << j + 1;
      moves += expected;
    }
    // One graph per serving, and one more for each time a radish moves.
    EXPECT_EQ(run.record.depth, static_cast<std::size_t>(diners + moves))
        << diners << " diners, seed " << seed;
  }
}

TEST(KitchenFolded, TakesTheSameExecutionsAsTheUnfoldedGraphWhereNoRadishBlocks) {
  // No radish: nothing is blocked, and the folded graph's arc order is the unfolded one's.
  KitchenRunConfig folded = foldedConfig(4, 2);
  folded.radishes = 0;
  KitchenRunConfig unfolded = folded;
  unfolded.graph_spec.clear();
  std::vector<std::string> executed[2];
  int i = 0;
  for (KitchenRunConfig* c : {&unfolded, &folded}) {
    std::vector<std::string>& into = executed[i++];
    c->after_execution = [&into](const KitchenWorld&, const Primitive& p) {
      into.push_back(toString(p));
    };
    ASSERT_EQ(runKitchenIdan(*c).record.status, RunStatus::kSolved);
  }
  EXPECT_FALSE(executed[0].empty());
  EXPECT_EQ(executed[0], executed[1]);
}

}  // namespace
}  // namespace tamp::domains::kitchen
