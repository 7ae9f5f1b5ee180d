// The PDDL baseline's TAMP loop on the symbolic clutter world, and its agreement with TMP-IDAN
// on the same instances.
#include <gtest/gtest.h>

#include <random>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/reachable_states.h"

namespace tamp::domains::clutter {
namespace {

PddlPlannerConfig planner(const std::string& name) {
  auto p = parsePddlPlannerName(name);
  EXPECT_TRUE(p) << name;
  p->time_limit_s = 30;
  return *p;
}

bool targetInHand(const std::vector<Location>& final, const ClutterInstance& inst) {
  const Location l = final[inst.target];
  return l == Location::kLeftHand || l == Location::kRightHand;
}

TEST(ClutterPddl, PlannerNames) {
  EXPECT_EQ(planner("astar-ff").name(), "astar-ff");
  EXPECT_EQ(planner("astar-lmcut@chain").encoding, "chain");
  EXPECT_EQ(planner("ucs").search, "ucs");
  EXPECT_EQ(planner("lama").name(), "lama");
  EXPECT_EQ(planner("lama@chain+rel").name(), "lama@chain+rel");
  EXPECT_EQ(planner("lama@conditional").encoding, "conditional");
  EXPECT_FALSE(parsePddlPlannerName("idan"));
  EXPECT_FALSE(parsePddlPlannerName("dijkstra-ff"));
}

TEST(ClutterPddl, EveryEncodingRemovesExactlyTheBlockingSetWithoutFailures) {
  for (const char* name :
       {"astar-blind", "astar-ff", "astar-lmcut", "astar-ff@conditional", "astar-ff@chain",
        "gbfs-ff", "lama", "lama@chain", "lama@conditional", "astar-ff@chain+rel",
        "astar-lmcut+rel", "gbfs-ff+rel", "lama+rel", "lama@chain+rel"}) {
    for (std::size_t objects : {4u, 8u}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const ClutterInstance inst =
            generateClutterInstance(testConfig(objects, seed, false).instance);
        std::vector<Location> final;
        const RunRecord r =
            runClutterPddl(inst, testConfig(objects, seed, false), planner(name), &final);
        SCOPED_TRACE(std::string(name) + ", " + std::to_string(objects) + " objects, seed " +
                     std::to_string(seed));
        ASSERT_EQ(r.status, RunStatus::kSolved);
        EXPECT_TRUE(targetInHand(final, inst));
        EXPECT_EQ(final.size(), objects);
        EXPECT_EQ(r.objects_rearranged, r.blocking_set_size);
        EXPECT_EQ(r.replans, 0u);
        EXPECT_GT(r.states_expanded, 0u);
        EXPECT_GE(r.states_registered, r.states_expanded);
      }
    }
  }
}

TEST(ClutterPddl, ReplansAfterFailuresAndStillSucceeds) {
  std::size_t replanned = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ClutterInstance inst = generateClutterInstance(testConfig(12, seed, true).instance);
    std::vector<Location> final;
    const RunRecord r =
        runClutterPddl(inst, testConfig(12, seed, true), planner("astar-ff"), &final);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(r.status, RunStatus::kSolved);
    EXPECT_TRUE(targetInHand(final, inst));
    EXPECT_EQ(r.plans, r.replans + 1);
    replanned += r.replans > 0;
  }
  EXPECT_GT(replanned, 0u);
}

TEST(ClutterPddl, UngraspableTargetIsUnsolvable) {
  ClutterInstance inst = generateClutterInstance(testConfig(4, 2, false).instance);
  inst.objects[inst.target].large = true;
  const RunRecord r = runClutterPddl(inst, testConfig(4, 2, false), planner("astar-blind"));
  EXPECT_EQ(r.status, RunStatus::kUnsolvable);
}

// Both planners on identical random instances: they agree on solvability, and optimal A* never
// re-arranges more objects than TMP-IDAN.
TEST(ClutterPddl, AgreesWithIdanOnRandomInstances) {
  std::mt19937_64 rng(99);
  int unsolvable = 0, solved = 0;
  for (int k = 0; k < 120; ++k) {
    ClutterRunConfig c = testConfig(3 + rng() % 10, 1000 + k, false);
    ClutterInstance inst = generateClutterInstance(c.instance);
    if (rng() % 5 == 0) inst.objects[inst.target].large = true;  // no grasp can take it
    const RunRecord idan = runClutterIdan(inst, c);
    const RunRecord astar = runClutterPddl(inst, c, planner("astar-lmcut"));
    SCOPED_TRACE("instance " + std::to_string(k));
    const bool idan_solved = idan.status == RunStatus::kSolved,
               astar_solved = astar.status == RunStatus::kSolved;
    EXPECT_EQ(idan_solved, astar_solved) << idan.status << " vs " << astar.status;
    if (idan_solved && astar_solved) {
      ++solved;
      EXPECT_LE(astar.objects_rearranged, idan.objects_rearranged);
    } else {
      ++unsolvable;
    }
  }
  EXPECT_GT(solved, 60);
  EXPECT_GT(unsolvable, 5);
}

// One accounting for both planners: TP = the planner's own work + every knowledge-base query its
// loop makes, and both loops do make KB queries on an instance with blockers.
TEST(RunAccounting, TaskPlanningIsCorePlusKnowledgeBaseForBothPlanners) {
  const ClutterRunConfig c = testConfig(16, 3, false);
  const ClutterInstance inst = generateClutterInstance(c.instance);
  const RunRecord idan = runClutterIdan(inst, c);
  const RunRecord pddl = runClutterPddl(inst, c, planner("astar-ff@chain+rel"));
  for (const RunRecord* r : {&idan, &pddl}) {
    SCOPED_TRACE(r->planner);
    ASSERT_EQ(r->status, RunStatus::kSolved);
    ASSERT_GT(r->blocking_set_size, 0u);
    EXPECT_GT(r->kb_time_s, 0.0);
    EXPECT_GT(r->tp_core_s, 0.0);
    EXPECT_DOUBLE_EQ(r->tp_time_s, r->tp_core_s + r->kb_time_s);
    EXPECT_DOUBLE_EQ(r->tp_core_s, r->tp_graph_s + r->tp_search_s + r->tp_grounding_s);
  }
  EXPECT_GT(idan.depth, 0u);
  EXPECT_EQ(idan.plans, 0u);
  EXPECT_GT(idan.hyperarcs_evaluated, 0u);
  EXPECT_EQ(idan.states_expanded, 0u);
  EXPECT_EQ(pddl.depth, 0u);
  EXPECT_GT(pddl.plans, 0u);
  EXPECT_EQ(pddl.hyperarcs_evaluated, 0u);
  EXPECT_GT(pddl.states_registered, 0u);
}

TEST(ClutterPddl, TheTimeLimitHoldsTheRunsTaskPlanning) {
  // 512 objects, every one written into the problem: grounding and LM-cut need seconds. The run
  // ends with time_limit in its first plan.
  const ClutterRunConfig c = testConfig(512, 1, false);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, c.instance);
  for (const double limit : {0.05, 0.3}) {
    PddlPlannerConfig p = planner("astar-lmcut@conditional");
    p.time_limit_s = limit;
    const RunRecord r = runClutterPddl(problem, c, p);
    EXPECT_EQ(r.status, RunStatus::kTimeLimit) << limit;
    EXPECT_EQ(r.plans, 1u) << limit;
  }
}

TEST(ClutterPddl, CountsTheReachableStatesOfTheFirstProblemWhenAsked) {
  ClutterRunConfig c = testConfig(8, 4, false);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, c.instance);
  const RunRecord plain = runClutterPddl(problem, c, planner("astar-ff"));
  EXPECT_EQ(plain.reachable_states, -1);
  EXPECT_EQ(plain.planner_options.count("count_states_limit"), 0u);

  c.count_states_limit = 1'000'000;
  std::vector<std::string> problems;
  const RunRecord counted = runClutterPddl(problem, c, planner("astar-ff"), nullptr, &problems);
  ASSERT_FALSE(problems.empty());
  const pddl::Domain domain = pddl::parseDomainFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                                                    pddl_writers::domainFile("clutter", "counts"));
  const pddl::GroundTask task =
      pddl::ground(domain, pddl::parseProblem(problems.front(), domain, "first.pddl"));
  EXPECT_EQ(counted.reachable_states, pddl::countReachableStates(task, 1'000'000));
  // Counting is the record's measurement, not the run's: the run itself is unchanged.
  EXPECT_GT(counted.reachable_states, static_cast<std::int64_t>(counted.states_registered));
  EXPECT_EQ(counted.states_registered, plain.states_registered);
  EXPECT_EQ(counted.planner_options.at("count_states_limit"), "1000000");

  c.count_states_limit = 10;  // far fewer than there are
  EXPECT_EQ(runClutterPddl(problem, c, planner("astar-ff")).reachable_states, -1);
}

}  // namespace
}  // namespace tamp::domains::clutter
