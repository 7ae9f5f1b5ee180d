// Nothing lost, geometric world: a few small seeds with the failure model on; after every
// execution the state accounts for every object once and agrees with the simulator (nothing
// fell, the grippers hold what the state says).
#include <gtest/gtest.h>

#include "clutter_test_config.h"
#include "nothing_lost.h"
#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/clutter/clutter_runs.h"

namespace tamp::domains::clutter {
namespace {

TEST(NothingLostGeometric, SmallSeedsWithFailures) {
  std::size_t executions = 0, failed = 0;
  // Seed 5 stores cylinder_0 after a hand-over: the retreat after the release must stay in the
  // arm's IK branch and not plan home through the object (retreat.h), or it sweeps it off.
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7}) {
    ClutterRunConfig config = testConfig(4, seed, true);
    NothingLostCheck check(false);
    config.after_execution = [&check](const ClutterWorld& w, const Primitive& p, bool ok) {
      check(w, p, ok);
    };
    const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, config.instance);
    const RunRecord r = runClutterIdan(problem, config);
    ASSERT_EQ(check.violation(), "") << "seed " << seed << ", " << r.status;
    EXPECT_EQ(check.executions(), r.executions);
    executions += r.executions;
    failed += r.execution_failures;
  }
  EXPECT_GT(executions, 6u);
  EXPECT_GT(failed, 0u) << "no failure drawn: the property was not tested under failures";
}

}  // namespace
}  // namespace tamp::domains::clutter
