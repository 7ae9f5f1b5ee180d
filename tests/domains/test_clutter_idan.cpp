// TMP-IDAN end to end on the symbolic clutter world: the target ends in hand, nothing is lost,
// without failures the re-arrangements are exactly the blocking set and d = that + 1, with
// failures retry graphs appear and runs still succeed, and unsolvable problems end clearly.
#include <gtest/gtest.h>

#include <map>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_runs.h"

namespace tamp::domains::clutter {
namespace {

// Every object is on the table, in storage, pushed aside or in a hand; at most one per hand.
void expectAccountedFor(const std::vector<Location>& final, std::size_t objects) {
  std::map<Location, std::size_t> count;
  for (Location l : final) ++count[l];
  EXPECT_EQ(final.size(), objects);
  EXPECT_LE(count[Location::kLeftHand], 1u);
  EXPECT_LE(count[Location::kRightHand], 1u);
}

bool targetInHand(const std::vector<Location>& final, const ClutterRunConfig& c) {
  const Location l = final[generateClutterInstance(c.instance).target];
  return l == Location::kLeftHand || l == Location::kRightHand;
}

TEST(ClutterIdan, WithoutFailuresRemovesExactlyTheBlockingSet) {
  std::size_t nontrivial = 0;
  for (std::size_t objects : {4u, 8u, 16u, 32u}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      std::vector<Location> final;
      const RunRecord r = runClutterIdan(testConfig(objects, seed, false), &final);
      SCOPED_TRACE(std::to_string(objects) + " objects, seed " + std::to_string(seed));
      ASSERT_EQ(r.status, RunStatus::kSolved);
      EXPECT_TRUE(targetInHand(final, testConfig(objects, seed, false)));
      expectAccountedFor(final, objects);
      EXPECT_EQ(r.objects_rearranged, r.blocking_set_size);
      EXPECT_EQ(r.depth, r.blocking_set_size + 1);
      EXPECT_EQ(r.retry_graphs, 0u);
      EXPECT_EQ(r.execution_failures, 0u);
      nontrivial += r.blocking_set_size > 0;
    }
  }
  EXPECT_GT(nontrivial, 5u) << "the instances must need re-arrangements";
}

TEST(ClutterIdan, WithFailuresRetryGraphsAppearAndRunsSucceed) {
  std::size_t with_retries = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<Location> final;
    const RunRecord r = runClutterIdan(testConfig(16, seed, true), &final);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(r.status, RunStatus::kSolved);
    EXPECT_TRUE(targetInHand(final, testConfig(16, seed, true)));
    expectAccountedFor(final, 16);
    // d = graphs ended in a failure node (one object stored or pushed each) + retry graphs + the
    // solved one; an object left in the second hand when the target is grasped also counts as
    // re-arranged, so d lies between these bounds.
    EXPECT_LE(r.depth, r.objects_rearranged + 1 + r.retry_graphs);
    EXPECT_GE(r.depth, r.objects_rearranged + r.retry_graphs);
    EXPECT_GE(r.objects_rearranged, r.blocking_set_size);
    if (r.retry_graphs > 0) {
      ++with_retries;
      EXPECT_GT(r.depth, r.objects_rearranged);
      EXPECT_GT(r.execution_failures, 0u);
    }
  }
  EXPECT_GT(with_retries, 0u);
}

TEST(ClutterIdan, SameSeedSameRun) {
  const RunRecord a = runClutterIdan(testConfig(16, 4, true)),
                  b = runClutterIdan(testConfig(16, 4, true));
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.executions, b.executions);
  EXPECT_EQ(a.execution_failures, b.execution_failures);
  EXPECT_EQ(a.mp_attempts, b.mp_attempts);
}

TEST(ClutterIdan, UngraspableTargetEndsWithNoFeasibleTransition) {
  ClutterInstance inst = generateClutterInstance(testConfig(4, 1, false).instance);
  inst.objects[inst.target].large = true;  // too wide for the gripper, and nothing to push
  for (auto& b : inst.blockers) b.clear();
  const RunRecord r = runClutterIdan(inst, testConfig(4, 1, false));
  EXPECT_EQ(r.status, RunStatus::kNoFeasibleTransition);
  EXPECT_EQ(r.depth, 1u);
}

TEST(ClutterIdan, DepthLimitEndsUnsolved) {
  // Find an instance that needs re-arrangements, then allow only one graph.
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    ClutterRunConfig c = testConfig(16, seed, false);
    if (runClutterIdan(c).blocking_set_size == 0) continue;
    c.depth_limit = 1;
    const RunRecord r = runClutterIdan(c);
    EXPECT_EQ(r.status, RunStatus::kDepthLimit);
    EXPECT_EQ(r.depth, 1u);
    return;
  }
  FAIL() << "no seed needed a re-arrangement";
}

TEST(ClutterIdan, TheTimeLimitEndsTheRunWhenTaskPlanningExceedsIt) {
  // A big instance whose full run needs many graphs: without a limit it is solved; with a limit
  // far below what its task planning needs (graph + search + knowledge base, tp_time_s) the loop
  // stops early with time_limit, after at most one step beyond the limit.
  ClutterRunConfig c = testConfig(2048, 1, false);
  c.time_limit_s = 0;
  const RunRecord full = runClutterIdan(c);
  ASSERT_EQ(full.status, RunStatus::kSolved);
  ASSERT_GT(full.depth, 20u);
  c.time_limit_s = 1e-5;
  const RunRecord limited = runClutterIdan(c);
  EXPECT_EQ(limited.status, RunStatus::kTimeLimit);
  EXPECT_LT(limited.depth, full.depth);
  EXPECT_GT(limited.tp_time_s, c.time_limit_s);
  EXPECT_EQ(limited.planner_options.at("time_limit_s"), std::to_string(c.time_limit_s));
}

TEST(ClutterIdan, TheRunsDeadlineStopsBothLoopsAtTheNextStep) {
  // The run's overall deadline passes during the third execution (the observer waits it out):
  // neither loop starts another primitive's motion planning or execution after it (TMP-IDAN
  // finishes the transition it is executing: grasp then store, one more primitive), and both end
  // with time_limit although task planning has time left. (On a machine too slow to reach the
  // third execution within the second, the deadline passes earlier: still nothing after it.)
  for (const char* planner : {"idan", "lama"}) {
    SCOPED_TRACE(planner);
    ClutterRunConfig c = testConfig(64, 1, false);
    const auto run = [&] {
      return std::string(planner) == "idan"
                 ? runClutterIdan(c)
                 : runClutterPddl(makeClutterProblem(WorldKind::kSymbolic, c.instance), c,
                                  *parsePddlPlannerName(planner));
    };
    const RunRecord full = run();
    ASSERT_EQ(full.status, RunStatus::kSolved);
    ASSERT_GT(full.executions, 6u);
    std::size_t seen = 0, after_deadline = 0;
    bool waited = false;
    c.after_execution = [&](const ClutterWorld&, const Primitive&, bool) {
      if (waited) {
        ++after_deadline;
      } else if (++seen == 3) {
        while (!c.deadline.expired()) {
        }
        waited = true;
      }
    };
    c.deadline = Deadline::in(1.0);
    const RunRecord limited = run();
    EXPECT_EQ(limited.status, RunStatus::kTimeLimit);
    EXPECT_LE(after_deadline, std::string(planner) == "idan" ? 1u : 0u);
    EXPECT_LT(limited.executions, full.executions);
    EXPECT_LT(limited.tp_time_s, c.time_limit_s);
  }
}

}  // namespace
}  // namespace tamp::domains::clutter
