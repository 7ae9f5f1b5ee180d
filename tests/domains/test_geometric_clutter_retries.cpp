// The geometric world with execution failures on: a failed execution grows a retry graph (TMP-IDAN)
// or a replan (PDDL), and the run still retrieves the target. (That the simulator and the clutter
// state agree on every object after every execution is checked by the world itself.)
#include <gtest/gtest.h>

#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_runs.h"

namespace tamp::domains::clutter {
namespace {

bool inHand(Location l) {
  return l == Location::kLeftHand || l == Location::kRightHand;
}

TEST(GeometricClutterRetries, AFailedExecutionGrowsARetryGraphAndTheRunStillSucceeds) {
  // Seed 1 at 4 objects: one blocker; with one candidate motion per transition, the failure
  // model's first draw fails a grasp, so Workflow 1 has no other candidate and grows a retry
  // graph. Failures are a function of (seed, kind, object, n), so the PDDL loop meets the same
  // failure and replans.
  ClutterRunConfig c;
  c.instance.objects = 4;
  c.instance.seed = 1;
  c.failures = true;
  c.candidates = 1;
  const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, c.instance);
  const ClutterInstance& inst = problem.instance;

  std::vector<Location> idan_final, pddl_final;
  const RunRecord idan = runClutterIdan(problem, c, &idan_final);
  ASSERT_EQ(idan.status, RunStatus::kSolved);
  EXPECT_GT(idan.execution_failures, 0u);
  EXPECT_GT(idan.retry_graphs, 0u);
  EXPECT_GT(idan.depth, idan.objects_rearranged + 1);  // retries deepen the network
  EXPECT_EQ(idan.depth, idan.objects_rearranged + 1 + idan.retry_graphs);
  EXPECT_TRUE(inHand(idan_final[inst.target]));

  const RunRecord pddl = runClutterPddl(problem, c, *parsePddlPlannerName("astar-ff"), &pddl_final);
  ASSERT_EQ(pddl.status, RunStatus::kSolved);
  EXPECT_EQ(pddl.execution_failures, idan.execution_failures);  // the same draws
  EXPECT_GT(pddl.replans, 0u);
  EXPECT_TRUE(inHand(pddl_final[inst.target]));
  // Both end with the same objects moved: the same blocker stored, the target in hand.
  EXPECT_EQ(pddl.objects_rearranged, idan.objects_rearranged);
}

}  // namespace
}  // namespace tamp::domains::clutter
