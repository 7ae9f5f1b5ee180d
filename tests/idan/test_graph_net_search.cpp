// GFTS / FNOTS semantics: AND, OR, infeasible marking, ties, and cost propagation against
// brute-force enumeration of solution trees on random DAGs.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "brute_force_and_or.h"
#include "random_and_or_graph.h"
#include "tamp/idan/graph_net_search.h"

namespace tamp::idan {
namespace {

struct Search {
  explicit Search(std::shared_ptr<const AndOrGraph> g) : graph(g), instance(g, 0, 0), gns(*g) {}
  std::vector<ArcId> feasible() {
    std::vector<ArcId> out;
    gns.feasibleTransitions(instance, out);
    return out;
  }
  std::vector<ArcId> optimal() {
    std::vector<ArcId> out;
    const auto f = feasible();
    gns.nextOptimalTransitions(instance, f, out);
    return out;
  }
  ArcId arc(const char* name) const { return *graph->findArc(name); }
  std::shared_ptr<const AndOrGraph> graph;
  AugmentedGraph instance;
  GraphNetSearch gns;
};

// INIT -> A, INIT -> B, {A, B} -> G (success), INIT -> F (failure, expensive).
std::shared_ptr<const AndOrGraph> andGraph() {
  AndOrGraphBuilder b("and");
  b.addRoot("INIT");
  const NodeId a = b.addNode("A"), bb = b.addNode("B"), g = b.addNode("G", Terminal::kSuccess);
  const NodeId f = b.addNode("F", Terminal::kFailure, 10);
  b.addAugmentedArc("to_a", a, 1);
  b.addAugmentedArc("to_b", bb, 1);
  b.addAugmentedArc("to_f", f, 1);
  b.addArc("join", {a, bb}, g, 1);
  return b.build();
}

TEST(GraphNetSearch, AndArcNeedsAllChildren) {
  Search s(andGraph());
  EXPECT_EQ(s.feasible(), (std::vector<ArcId>{s.arc("to_a"), s.arc("to_b"), s.arc("to_f")}));
  s.instance.recordExecution(s.arc("to_a"));
  auto f = s.feasible();
  EXPECT_EQ(std::count(f.begin(), f.end(), s.arc("join")), 0) << "B is not achieved yet";
  s.instance.recordExecution(s.arc("to_b"));
  f = s.feasible();
  EXPECT_EQ(std::count(f.begin(), f.end(), s.arc("join")), 1);
}

TEST(GraphNetSearch, AndCostSumsChildren) {
  Search s(andGraph());
  // Success costs 1 + 1 + 1 = 3 through the AND arc; failure costs 1 + 10.
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("to_a"), s.arc("to_b")}));
  EXPECT_DOUBLE_EQ(s.gns.remainingCost(), 3.0);
  s.instance.recordExecution(s.arc("to_a"));
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("to_b")}));
  EXPECT_DOUBLE_EQ(s.gns.remainingCost(), 2.0);
}

// Three OR alternatives into the success node with costs 1, 2, 2.
std::shared_ptr<const AndOrGraph> orGraph() {
  AndOrGraphBuilder b("or");
  b.addRoot("INIT");
  const NodeId g = b.addNode("G", Terminal::kSuccess);
  b.addAugmentedArc("cheap", g, 1);
  b.addAugmentedArc("mid_a", g, 2);
  b.addAugmentedArc("mid_b", g, 2);
  return b.build();
}

TEST(GraphNetSearch, OrTakesCheapestAlternative) {
  Search s(orGraph());
  EXPECT_EQ(s.feasible().size(), 3u);
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("cheap")}));
}

TEST(GraphNetSearch, InfeasibleMovesChoiceToNextCheapestAndKeepsTies) {
  Search s(orGraph());
  s.instance.markInfeasible(s.arc("cheap"));
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("mid_a"), s.arc("mid_b")}));
  s.instance.markInfeasible(s.arc("mid_a"));
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("mid_b")}));
  s.instance.markInfeasible(s.arc("mid_b"));
  EXPECT_TRUE(s.feasible().empty());
  EXPECT_TRUE(s.optimal().empty());
  EXPECT_TRUE(std::isinf(s.gns.remainingCost()));
}

TEST(GraphNetSearch, RuntimeCostUpdateChangesChoice) {
  Search s(orGraph());
  s.instance.setArcCost(s.arc("cheap"), 5);
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("mid_a"), s.arc("mid_b")}));
}

TEST(GraphNetSearch, DeadEndArcsAreFeasibleButNotOptimal) {
  AndOrGraphBuilder b("dead_end");
  b.addRoot("INIT");
  const NodeId dead = b.addNode("dead_end"), g = b.addNode("G", Terminal::kSuccess);
  b.addAugmentedArc("to_dead_end", dead, 0);
  b.addAugmentedArc("to_goal", g, 4);
  Search s(b.build());
  EXPECT_EQ(s.feasible().size(), 2u);
  EXPECT_EQ(s.optimal(), (std::vector<ArcId>{s.arc("to_goal")}));
}

// Random DAGs with random achieved nodes, infeasible arcs and cost updates: the costs and the
// set of optimal arcs match brute-force enumeration of all solution trees.
TEST(GraphNetSearch, MatchesBruteForceOnRandomDags) {
  std::mt19937_64 rng(20261213);
  int checked = 0, with_ties = 0, unsolvable = 0;
  while (checked < 250) {
    test::RandomGraphOptions options;
    options.nodes = 4 + rng() % 9;
    auto graph = test::randomAndOrGraph(rng, options);
    AugmentedGraph instance(graph, 0, 0);
    for (ArcId a = 0; a < graph->numArcs(); ++a) {
      if (rng() % 6 == 0) instance.markInfeasible(a);
      if (rng() % 8 == 0) instance.setArcCost(a, static_cast<double>(rng() % 4) + 0.5);
    }
    for (NodeId v = 1; v < graph->numNodes(); ++v)
      if (rng() % 7 == 0 && graph->node(v).terminal == Terminal::kNone) {
        // Achieve v the way a run would: through one of its arcs.
        instance.recordExecution(graph->arcsInto(v)[0]);
      }
    if (test::countPolicies(instance) > 20000) continue;

    const test::BruteForceResult expected = test::bruteForceOptimal(instance);
    GraphNetSearch search(*graph);
    std::vector<ArcId> feasible, optimal;
    search.feasibleTransitions(instance, feasible);
    search.nextOptimalTransitions(instance, feasible, optimal);

    if (std::isinf(expected.best_cost)) {
      ++unsolvable;
      EXPECT_TRUE(std::isinf(search.remainingCost()));
      EXPECT_TRUE(optimal.empty());
    } else {
      EXPECT_TRUE(sameCost(search.remainingCost(), expected.best_cost))
          << search.remainingCost() << " vs brute force " << expected.best_cost;
      std::vector<ArcId> expected_optimal;
      for (ArcId a : feasible)
        if (expected.arcs_on_optimal.count(a)) expected_optimal.push_back(a);
      EXPECT_EQ(optimal, expected_optimal);
      EXPECT_FALSE(optimal.empty()) << "a finite optimum always has a feasible frontier arc";
      for (ArcId a = 0; a < graph->numArcs(); ++a)
        EXPECT_EQ(search.onOptimalSolution(a), expected.arcs_on_optimal.count(a) == 1)
            << "arc " << graph->arc(a).name;
      with_ties += optimal.size() > 1;
    }
    ++checked;
  }
  // The generator must exercise what it is meant to: ties and unsolvable instances.
  EXPECT_GT(with_ties, 10);
  EXPECT_GT(unsolvable, 0);
}

}  // namespace
}  // namespace tamp::idan
