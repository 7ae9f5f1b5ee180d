// DOT output of graphs and networks: well formed, names what it should, and renders with
// Graphviz when it is installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tamp/common/process.h"
#include "tamp/idan/dot_export.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_planner.h"

namespace tamp::idan {
namespace {

// A three-graph network: failure terminal, retry, then solved.
TaskPlanner scriptedNetwork() {
  TaskPlanner planner(loadGraphSpec(TAMP_DOMAINS_DIR "/clutter/clutter.graph.yaml"));
  const AndOrGraph& g = planner.network().graph();
  planner.newAugmentedGraph(0);
  planner.markInfeasible(*g.findArc("grasp_target"));
  planner.update(*g.findArc("push_largest_object"), 1);
  planner.retry();
  planner.update(*g.findArc("grasp_target"), 2);
  planner.update(*g.findArc("lift_target"), 3);
  return planner;
}

void expectBalanced(const std::string& dot) {
  int depth = 0;
  for (char c : dot) {
    depth += c == '{';
    depth -= c == '}';
    ASSERT_GE(depth, 0);
  }
  EXPECT_EQ(depth, 0);
}

void expectRenders(const std::string& dot, const std::string& name) {
#ifdef TAMP_DOT_EXECUTABLE
  const auto dir = std::filesystem::temp_directory_path();
  const auto in = dir / (name + ".dot"), out = dir / (name + ".svg");
  std::ofstream(in) << dot;
  const auto r =
      common::runProcess({TAMP_DOT_EXECUTABLE, "-Tsvg", in.string(), "-o" + out.string()}, "",
                         (dir / (name + ".err")).string());
  ASSERT_TRUE(r.started && r.exit_code == 0) << "dot rejected " << in;
  std::ifstream svg(out);
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
#else
  (void)dot;
  GTEST_SKIP() << "Graphviz not installed: " << name << " checked for structure only";
#endif
}

TEST(DotExport, NetworkShowsGraphsTransitionsAndExecutedArcs) {
  TaskPlanner planner = scriptedNetwork();
  ASSERT_EQ(planner.status(), NetworkStatus::kSolved);
  std::ostringstream dot;
  writeNetworkDot(dot, planner.network());
  const std::string text = dot.str();
  expectBalanced(text);
  for (const char* expected : {"rankdir=LR", "cluster_g0", "cluster_g1", "cluster_g2", "INIT#2",
                               "label=\"failure\"", "label=\"retry\"", "color=blue", "solved"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected;
  EXPECT_EQ(text.find("cluster_g3"), std::string::npos);
  expectRenders(text, "tamp_network");
}

TEST(DotExport, DeepNetworkIsElided) {
  TaskPlanner planner(loadGraphSpec(TAMP_DOMAINS_DIR "/clutter/clutter.graph.yaml"));
  planner.newAugmentedGraph(0);
  for (int i = 0; i < 100; ++i) planner.retry();
  std::ostringstream dot;
  writeNetworkDot(dot, planner.network(), NetworkDotOptions{10});
  const std::string text = dot.str();
  expectBalanced(text);
  EXPECT_NE(text.find("91 graphs elided"), std::string::npos);
  EXPECT_NE(text.find("cluster_g100"), std::string::npos);
  EXPECT_EQ(text.find("cluster_g50"), std::string::npos);
  expectRenders(text, "tamp_deep_network");
}

TEST(DotExport, EveryDomainGraphRenders) {
  for (const char* spec :
       {"pick_place/pick_place", "clutter/clutter", "hanoi/hanoi", "kitchen/kitchen"}) {
    auto graph = loadGraphSpec(std::string(TAMP_DOMAINS_DIR) + "/" + spec + ".graph.yaml");
    std::ostringstream dot;
    writeDot(dot, *graph);
    expectBalanced(dot.str());
    for (ArcId a = 0; a < graph->numArcs(); ++a)
      EXPECT_NE(dot.str().find("g_a" + std::to_string(a) + " "), std::string::npos);
    expectRenders(dot.str(), graph->name());
  }
}

}  // namespace
}  // namespace tamp::idan
