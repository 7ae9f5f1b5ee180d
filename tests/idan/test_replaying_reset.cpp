// The earlier software's reset, reproduced: it adds work and keeps every graph, but the network's
// choices are those of the in-place reset; what it replays is what the finished graph holds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_planner.h"

namespace tamp::idan {
namespace {

std::shared_ptr<const AndOrGraph> clutter() {
  static auto graph = loadGraphSpec(TAMP_DOMAINS_DIR "/clutter/clutter.graph.yaml");
  return graph;
}

ArcId arc(const char* name) {
  return *clutter()->findArc(name);
}

// Grows `graphs` failure-terminal graphs (remove the closest object, store it) and returns every
// optimal-transition list the planner offered on the way.
std::vector<std::vector<ArcId>> removeObjects(TaskPlanner& planner, int graphs) {
  std::vector<std::vector<ArcId>> offered;
  planner.newAugmentedGraph(0);
  for (int g = 0; g < graphs; ++g) {
    planner.markInfeasible(arc("grasp_target"));
    planner.markInfeasible(arc("push_largest_object"));
    for (const char* step : {"grasp_object_closest_to_target", "store_from_right_arm_a"}) {
      const auto ots = planner.nextOptimalTransitions();
      offered.emplace_back(ots.begin(), ots.end());
      planner.update(arc(step), static_cast<ConfigurationId>(2 * g + 1));
    }
  }
  return offered;
}

std::size_t startLeaves() {
  return clutter()->startLeaves().size();
}

TEST(ReplayingReset, SameChoicesAsTheInPlaceReset) {
  TaskPlanner in_place(clutter());
  TaskPlanner replaying(clutter(), {100, NetworkReset::kReplayAll});
  EXPECT_EQ(removeObjects(in_place, 5), removeObjects(replaying, 5));
  EXPECT_EQ(in_place.network().depth(), 6u);
  EXPECT_EQ(replaying.network().depth(), 6u);
  EXPECT_EQ(in_place.network().replayingReset(), nullptr);
  ASSERT_NE(replaying.network().replayingReset(), nullptr);
}

TEST(ReplayingReset, KeepsEveryGraphAndReplaysWhatEachFinishedGraphHolds) {
  TaskPlanner planner(clutter(), {100, NetworkReset::kReplayAll});
  removeObjects(planner, 3);
  const ReplayingReset& r = *planner.network().replayingReset();
  EXPECT_EQ(r.keptGraphs(), 6u);  // per reset the finished graph and its replayed copy
  // Each finished graph: its start leaves and the two achieved parents, then its two arcs.
  EXPECT_EQ(r.replayedItems(), 3 * (startLeaves() + 2 + 2));
  EXPECT_GT(r.feasibleArcsSeen(), 0u);
  TaskPlanner in_place(clutter());
  removeObjects(in_place, 3);
  EXPECT_GT(planner.network().memoryBytes(), in_place.network().memoryBytes());
}

TEST(ReplayingReset, NamesRoundTrip) {
  NetworkReset reset = NetworkReset::kInPlace;
  ASSERT_TRUE(parseNetworkReset("replay-all", reset));
  EXPECT_EQ(reset, NetworkReset::kReplayAll);
  EXPECT_STREQ(toString(reset), "replay-all");
  ASSERT_TRUE(parseNetworkReset("in-place", reset));
  EXPECT_EQ(reset, NetworkReset::kInPlace);
  EXPECT_FALSE(parseNetworkReset("scan", reset));
}

}  // namespace
}  // namespace tamp::idan
