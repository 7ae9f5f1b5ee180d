// Workflow 1 on the symbolic clutter world: a transition for which the motion planner finds no
// motion (P empty) is a NULL answer, and TMP-IDAN grows a new graph from the same configuration
// (paper 6.1.1/6.2) instead of marking the arc infeasible in the graph it was chosen in.
#include <gtest/gtest.h>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_idan_interface.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/symbolic_motion_planner.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"

namespace tamp::domains::clutter {
namespace {

// The symbolic motion planner, except that its first `refusals` queries find no motion (and
// nothing in the way): what a sampling planner meets when its attempts all time out.
class RefusingMotionPlanner final : public ClutterMotionPlanner {
 public:
  explicit RefusingMotionPlanner(int refusals) : refusals_(refusals) {}
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override {
    ++queries_;
    if (refusals_ > 0) {
      --refusals_;
      return 0;
    }
    return inner_.simulate(plan, state);
  }
  std::size_t attempts() const override { return inner_.attempts(); }
  double seconds() const override { return inner_.seconds(); }
  int queries() const { return queries_; }

 private:
  SymbolicMotionPlanner inner_{2};
  int refusals_;
  int queries_ = 0;
};

TEST(ClutterMotionFailure, AMotionFailureGrowsAGraph) {
  const ClutterRunConfig c = testConfig(8, 3, false);
  const ClutterInstance instance = generateClutterInstance(c.instance);
  const auto graph = idan::loadGraphSpec(defaultClutterGraphSpec());
  for (int refusals : {0, 1, 3}) {
    SCOPED_TRACE(std::to_string(refusals) + " refused queries");
    SymbolicClutterWorld world(instance, FailureModel::none(), instance.seed);
    ClutterKnowledgeBase kb(instance);
    RefusingMotionPlanner planner(refusals);
    ClutterIdanInterface tmp(world, kb, planner);
    const idan::TmpIdanResult r = idan::runTmpIdan(graph, tmp);
    ASSERT_EQ(r.status, idan::NetworkStatus::kSolved);
    // Each refusal is a NULL and a new graph on the same configuration; the run then proceeds
    // exactly as without it: d = re-arrangements + 1 + the graphs the refusals grew.
    EXPECT_EQ(r.retry_graphs, static_cast<std::size_t>(refusals));
    EXPECT_EQ(r.null_results, static_cast<std::size_t>(refusals));
    EXPECT_EQ(r.no_motion, 0u);
    EXPECT_EQ(r.depth, world.state().objectsRearranged() + 1 + static_cast<std::size_t>(refusals));
    EXPECT_EQ(world.failures(), 0u);
  }
}

}  // namespace
}  // namespace tamp::domains::clutter
