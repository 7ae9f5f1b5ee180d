// The domain graph specs under domains/ load and behave as their comments say.
#include <gtest/gtest.h>

#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_planner.h"

namespace tamp::idan {
namespace {

std::shared_ptr<const AndOrGraph> load(const std::string& spec) {
  return loadGraphSpec(std::string(TAMP_DOMAINS_DIR) + "/" + spec + ".graph.yaml");
}

std::vector<std::string> names(const AndOrGraph& g, std::span<const ArcId> arcs) {
  std::vector<std::string> out;
  for (ArcId a : arcs) out.push_back(g.arc(a).name);
  return out;
}

TEST(DomainGraphs, SizesAndTerminals) {
  struct Expected {
    const char* spec;
    std::size_t nodes, arcs;
  };
  for (const Expected& e :
       {Expected{"pick_place/pick_place", 6, 5}, Expected{"clutter/clutter", 7, 9},
        Expected{"hanoi/hanoi", 20, 38}, Expected{"kitchen/kitchen", 18, 19}}) {
    auto g = load(e.spec);
    EXPECT_EQ(g->numNodes(), e.nodes) << e.spec;
    EXPECT_EQ(g->numArcs(), e.arcs) << e.spec;
    ASSERT_TRUE(g->root()) << e.spec;
    bool success = false, failure = false;
    for (NodeId t : g->terminals()) {
      success |= g->node(t).terminal == Terminal::kSuccess;
      failure |= g->node(t).terminal == Terminal::kFailure;
    }
    EXPECT_TRUE(success && failure) << e.spec << " grows a network: it needs both terminals";
  }
}

TEST(DomainGraphs, PickPlaceNeedsClearObjectAndEmptyGripper) {
  auto g = load("pick_place/pick_place");
  TaskPlanner p(g);
  p.newAugmentedGraph(0);
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            (std::vector<std::string>{"h4_perceive_object", "h4_check_gripper"}));
  p.update(*g->findArc("h4_perceive_object"), 0);
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"h4_check_gripper"});
  p.update(*g->findArc("h4_check_gripper"), 0);
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"h1_pick"});
}

TEST(DomainGraphs, ClutterFollowsThePapersOrderOfChoices) {
  auto g = load("clutter/clutter");
  TaskPlanner p(g);
  p.newAugmentedGraph(0);
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"grasp_target"});
  p.markInfeasible(*g->findArc("grasp_target"));
  // Pushing (2 + 10) is cheaper than grasping and storing a blocker (2 + 1 + 10): the knowledge
  // base rules the push out unless the blocker is too large to grasp.
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"push_largest_object"});
  p.markInfeasible(*g->findArc("push_largest_object"));
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            std::vector<std::string>{"grasp_object_closest_to_target"});
  p.markInfeasible(*g->findArc("grasp_object_closest_to_target"));
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            std::vector<std::string>{"grasp_object_closest_to_arms"});
  p.update(*g->findArc("grasp_object_closest_to_arms"), 1);
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            std::vector<std::string>{"store_from_right_arm_b"});
  p.markInfeasible(*g->findArc("store_from_right_arm_b"));  // held by the left arm
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"store_by_handover_b"});
  EXPECT_EQ(g->arc(*g->findArc("store_by_handover_b")).actions.size(), 3u);
}

TEST(DomainGraphs, HanoiOffersEveryMoveAsATie) {
  auto g = load("hanoi/hanoi");
  TaskPlanner p(g);
  p.newAugmentedGraph(0);
  p.update(*g->findArc("update_scene"), 0);
  EXPECT_EQ(p.nextOptimalTransitions().size(), 6u);
  // The knowledge base selects one legal move (1 -> 3) and rules out the others.
  for (const char* other :
       {"select_move_12", "select_move_21", "select_move_23", "select_move_31", "select_move_32"})
    p.markInfeasible(*g->findArc(other));
  p.update(*g->findArc("select_move_13"), 0);
  p.update(*g->findArc("pick_from_1_for_3"), 0);
  // Placing directly (1) is cheaper than a handover (2 + 0 + 1).
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            (std::vector<std::string>{"place_1_on_2", "place_1_on_3"}));
  p.markInfeasible(*g->findArc("place_1_on_2"));
  p.markInfeasible(*g->findArc("place_1_on_3"));
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()),
            (std::vector<std::string>{"hand_to_left_from_1", "hand_to_right_from_1"}));
}

TEST(DomainGraphs, KitchenPutsTheRadishBackOnlyAfterStagingTheCabbage) {
  auto g = load("kitchen/kitchen");
  TaskPlanner p(g);
  p.newAugmentedGraph(0);
  p.update(*g->findArc("go_to_working_table"), 0);
  p.markInfeasible(*g->findArc("nothing_blocks"));
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"move_radish_aside"});
  p.update(*g->findArc("move_radish_aside"), 1);
  p.update(*g->findArc("radish_moved"), 1);
  p.update(*g->findArc("pick_cabbage"), 2);
  auto feasible = names(*g, p.feasibleTransitions());
  EXPECT_EQ(std::count(feasible.begin(), feasible.end(), "put_radish_back"), 0)
      << "AND arc: the cabbage is not staged yet";
  p.update(*g->findArc("stage_cabbage"), 3);
  p.markInfeasible(*g->findArc("no_radish_to_restore"));
  EXPECT_EQ(names(*g, p.nextOptimalTransitions()), std::vector<std::string>{"put_radish_back"});
}

}  // namespace
}  // namespace tamp::idan
