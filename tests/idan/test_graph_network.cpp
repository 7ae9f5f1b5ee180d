// Network growth (failure terminal, retry), solving at depth d, the depth limit, the
// no-transition exit, the compact summaries and the replaying reset, through the TaskPlanner
// facade.
#include <gtest/gtest.h>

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

std::vector<ArcId> optimal(TaskPlanner& p) {
  const auto ots = p.nextOptimalTransitions();
  return {ots.begin(), ots.end()};
}

TEST(GraphNetwork, SolvedAtDepthOneWhenTargetIsFree) {
  TaskPlanner planner(clutter());
  planner.newAugmentedGraph(7);
  ASSERT_EQ(optimal(planner), std::vector<ArcId>{arc("grasp_target")});
  EXPECT_EQ(planner.update(arc("grasp_target"), 8), UpdateEffect::kAdvanced);
  ASSERT_EQ(optimal(planner), std::vector<ArcId>{arc("lift_target")});
  EXPECT_EQ(planner.update(arc("lift_target"), 9), UpdateEffect::kSolved);
  EXPECT_EQ(planner.status(), NetworkStatus::kSolved);
  EXPECT_EQ(planner.network().depth(), 1u);
  ASSERT_EQ(planner.network().finishedGraphs().size(), 1u);
  const GraphSummary& s = planner.network().finishedGraphs()[0];
  EXPECT_EQ(s.configuration, 7u);
  EXPECT_EQ(s.outcome, GraphOutcome::kSolved);
  const auto executed = planner.network().executedArcs(s);
  EXPECT_EQ(std::vector<ArcId>(executed.begin(), executed.end()),
            (std::vector<ArcId>{arc("grasp_target"), arc("lift_target")}));
}

TEST(GraphNetwork, FailureTerminalGrowsGraphWithNewConfiguration) {
  TaskPlanner planner(clutter());
  planner.newAugmentedGraph(0);
  planner.markInfeasible(arc("grasp_target"));
  ASSERT_EQ(optimal(planner), std::vector<ArcId>{arc("push_largest_object")});
  planner.markInfeasible(arc("push_largest_object"));  // the blocker is small enough to grasp
  ASSERT_EQ(optimal(planner), std::vector<ArcId>{arc("grasp_object_closest_to_target")});
  planner.update(arc("grasp_object_closest_to_target"), 1);
  ASSERT_EQ(optimal(planner), std::vector<ArcId>{arc("store_from_right_arm_a")});
  EXPECT_EQ(planner.update(arc("store_from_right_arm_a"), 2), UpdateEffect::kGrewGraph);

  EXPECT_EQ(planner.status(), NetworkStatus::kRunning);
  EXPECT_EQ(planner.network().depth(), 2u);
  EXPECT_EQ(planner.currentGraph().index(), 1u);
  EXPECT_EQ(planner.currentGraph().configuration(), 2u);
  EXPECT_EQ(planner.currentGraph().rootLabel(), "INIT#1");
  EXPECT_EQ(planner.network().finishedGraphs()[0].outcome, GraphOutcome::kFailureTerminal);
  // The new graph starts fresh: the infeasible mark of graph 0 does not carry over.
  EXPECT_EQ(optimal(planner), std::vector<ArcId>{arc("grasp_target")});
}

TEST(GraphNetwork, RetryGraphKeepsTheConfiguration) {
  TaskPlanner planner(clutter());
  planner.newAugmentedGraph(5);
  planner.markInfeasible(arc("grasp_target"));
  EXPECT_EQ(planner.retry(), UpdateEffect::kGrewGraph);
  EXPECT_EQ(planner.network().depth(), 2u);
  EXPECT_EQ(planner.currentGraph().configuration(), 5u);
  EXPECT_EQ(planner.network().finishedGraphs()[0].outcome, GraphOutcome::kRetry);
  EXPECT_EQ(planner.network().finishedGraphs()[0].num_executed, 0u);
}

TEST(GraphNetwork, RetryAfterProgressBindsTheCurrentConfiguration) {
  TaskPlanner planner(clutter());
  planner.newAugmentedGraph(5);
  planner.markInfeasible(arc("grasp_target"));
  planner.update(arc("grasp_object_closest_to_target"), 6);  // object now in hand
  planner.retry();                                           // storing failed every time
  EXPECT_EQ(planner.currentGraph().configuration(), 6u);
}

TEST(GraphNetwork, DepthLimitEndsUnsolved) {
  TaskPlannerOptions options;
  options.depth_limit = 3;
  TaskPlanner planner(clutter(), options);
  planner.newAugmentedGraph(0);
  EXPECT_EQ(planner.retry(), UpdateEffect::kGrewGraph);
  EXPECT_EQ(planner.retry(), UpdateEffect::kGrewGraph);
  EXPECT_EQ(planner.retry(), UpdateEffect::kNetworkEnded);
  EXPECT_EQ(planner.status(), NetworkStatus::kDepthLimit);
  EXPECT_EQ(planner.network().depth(), 3u);
  EXPECT_TRUE(planner.nextOptimalTransitions().empty());
}

TEST(GraphNetwork, NoFeasibleTransitionEndsTheNetwork) {
  TaskPlanner planner(clutter());
  planner.newAugmentedGraph(0);
  for (const char* name : {"grasp_target", "push_largest_object", "grasp_object_closest_to_target",
                           "grasp_object_closest_to_arms"})
    planner.markInfeasible(arc(name));
  EXPECT_TRUE(planner.feasibleTransitions().empty());
  planner.reportNoTransition();
  EXPECT_EQ(planner.status(), NetworkStatus::kNoFeasibleTransition);
  EXPECT_EQ(planner.network().depth(), 1u);
}

TEST(GraphNetwork, DeepNetworkKeepsOnlySummaries) {
  TaskPlannerOptions options;
  options.depth_limit = 1'000'000;
  TaskPlanner planner(clutter(), options);
  planner.newAugmentedGraph(0);
  const std::size_t start_bytes = planner.network().memoryBytes();
  const std::size_t depth = 20000;
  for (std::size_t i = 1; i < depth; ++i) {
    planner.markInfeasible(arc("grasp_target"));
    planner.update(arc("push_largest_object"), i);
  }
  EXPECT_EQ(planner.network().depth(), depth);
  EXPECT_EQ(planner.currentGraph().configuration(), depth - 1);
  const double bytes_per_graph =
      static_cast<double>(planner.network().memoryBytes() - start_bytes) / depth;
  // A summary (24 bytes) and one executed arc (4 bytes), with vector growth slack (<= 2x).
  EXPECT_LT(bytes_per_graph, 64.0);
  const GraphSummary& s = planner.network().finishedGraphs()[depth / 2];
  EXPECT_EQ(s.outcome, GraphOutcome::kFailureTerminal);
  EXPECT_EQ(planner.network().executedArcs(s)[0], arc("push_largest_object"));
}

// The earlier software's reset, reproduced: it adds work and keeps every graph, but the network's
// choices are those of the in-place reset; what it replays is what the finished graph holds.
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
