// Structure built by AndOrGraphBuilder and the defects it refuses.
#include <gtest/gtest.h>

#include "tamp/idan/and_or_graph.h"

namespace tamp::idan {
namespace {

TEST(AndOrGraph, AdjacencyOrderAndLeaves) {
  AndOrGraphBuilder b("g");
  const NodeId root = b.addRoot("INIT");
  const NodeId x = b.addNode("x"), leaf = b.addNode("leaf"), g = b.addNode("g", Terminal::kSuccess);
  const ArcId a0 = b.addAugmentedArc("a0", x, 1);
  b.addAugmentedArc("to_leaf", leaf, 1);
  const ArcId a1 = b.addArc("a1", {x, leaf}, g, 2);
  const ArcId a2 = b.addArc("a2", {leaf}, g, 5);
  auto graph = b.build();
  EXPECT_EQ(graph->root(), root);
  EXPECT_TRUE(graph->arc(a0).augmented);
  EXPECT_FALSE(graph->arc(a1).augmented);
  auto into_g = graph->arcsInto(g);
  EXPECT_EQ(std::vector<ArcId>(into_g.begin(), into_g.end()), (std::vector<ArcId>{a1, a2}));
  auto children = graph->childrenOf(a1);
  EXPECT_EQ(std::vector<NodeId>(children.begin(), children.end()), (std::vector<NodeId>{x, leaf}));
  auto leaves = graph->startLeaves();
  EXPECT_EQ(std::vector<NodeId>(leaves.begin(), leaves.end()), (std::vector<NodeId>{root}));
  // Every child comes before its parent in the topological order.
  std::vector<std::size_t> position(graph->numNodes());
  const auto order = graph->topologicalOrder();
  ASSERT_EQ(order.size(), graph->numNodes());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = k;
  for (ArcId a = 0; a < graph->numArcs(); ++a)
    for (NodeId c : graph->childrenOf(a)) EXPECT_LT(position[c], position[graph->arc(a).parent]);
}

GraphDefect::Kind defectOf(AndOrGraphBuilder& b) {
  auto defect = b.findDefect();
  EXPECT_TRUE(defect.has_value());
  EXPECT_THROW(b.build(), GraphError);
  return defect ? defect->kind : GraphDefect::Kind::kBadRoot;
}

TEST(AndOrGraph, RejectsCycle) {
  AndOrGraphBuilder b("g");
  b.addRoot("INIT");
  const NodeId x = b.addNode("x"), y = b.addNode("y"), g = b.addNode("g", Terminal::kSuccess);
  b.addAugmentedArc("start", x, 1);
  b.addArc("xy", {x}, y, 1);
  b.addArc("yx", {y}, x, 1);
  b.addArc("done", {y}, g, 1);
  auto defect = b.findDefect();
  ASSERT_TRUE(defect);
  EXPECT_EQ(defect->kind, GraphDefect::Kind::kCycle);
  ASSERT_TRUE(defect->arc);
  EXPECT_TRUE(*defect->arc == 1 || *defect->arc == 2) << "the arc named is on the cycle";
}

TEST(AndOrGraph, RejectsMissingSuccess) {
  AndOrGraphBuilder b("g");
  b.addRoot("INIT");
  b.addAugmentedArc("a", b.addNode("f", Terminal::kFailure), 1);
  EXPECT_EQ(defectOf(b), GraphDefect::Kind::kNoSuccessTerminal);
}

TEST(AndOrGraph, RejectsSuccessUnreachableFromRoot) {
  AndOrGraphBuilder b("g");
  b.addRoot("INIT");
  const NodeId x = b.addNode("x"), y = b.addNode("y"), g = b.addNode("g", Terminal::kSuccess);
  b.addAugmentedArc("a", x, 1);
  b.addArc("needs_y", {x, y}, g, 1);  // nothing leads to y, and only the root holds at start
  auto defect = b.findDefect();
  ASSERT_TRUE(defect);
  EXPECT_EQ(defect->kind, GraphDefect::Kind::kSuccessUnreachable);
  EXPECT_EQ(defect->node, g);
  EXPECT_THROW(b.build(), GraphError);
}

TEST(AndOrGraph, WithoutRootEveryLeafHoldsAtStart) {
  AndOrGraphBuilder b("legacy_like");
  const NodeId x = b.addNode("x"), y = b.addNode("y"), g = b.addNode("g", Terminal::kSuccess);
  b.addArc("needs_both", {x, y}, g, 1);
  auto graph = b.build();
  auto leaves = graph->startLeaves();
  EXPECT_EQ(std::vector<NodeId>(leaves.begin(), leaves.end()), (std::vector<NodeId>{x, y}));
}

TEST(AndOrGraph, RejectsNegativeCostMissingRoleDuplicate) {
  {
    AndOrGraphBuilder b("g");
    b.addRoot("INIT");
    b.addAugmentedArc("a", b.addNode("s", Terminal::kSuccess), -1);
    EXPECT_EQ(defectOf(b), GraphDefect::Kind::kNegativeCost);
  }
  {
    AndOrGraphBuilder b("g");
    b.addRoot("INIT");
    b.addAugmentedArc("a", b.addNode("s", Terminal::kSuccess), 1, {Action{"grasp", "", {}}});
    EXPECT_EQ(defectOf(b), GraphDefect::Kind::kMissingRole);
  }
  {
    AndOrGraphBuilder b("g");
    b.addRoot("INIT");
    const NodeId s = b.addNode("s", Terminal::kSuccess);
    b.addNode("s");
    b.addAugmentedArc("a", s, 1);
    EXPECT_EQ(defectOf(b), GraphDefect::Kind::kDuplicateName);
  }
}

}  // namespace
}  // namespace tamp::idan
