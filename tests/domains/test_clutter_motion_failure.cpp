// Workflow 1 on the symbolic clutter world: a transition for which the motion planner finds no
// motion (P empty) is a NULL answer, and TMP-IDAN grows a new graph from the same configuration
// (paper 6.1.1/6.2) instead of marking the arc infeasible in the graph it was chosen in.
#include <gtest/gtest.h>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_action_binding.h"
#include "tamp/domains/clutter/clutter_idan_interface.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/symbolic_motion_planner.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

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

// The symbolic motion planner, except that a place into storage never has a motion and nothing is
// in the way: what the geometric world's place meets when the held object touches a neighbour
// from the start (the world stays as it is, so every retry would ask the same question again).
class NoPlaceMotionPlanner final : public ClutterMotionPlanner {
 public:
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override {
    obstruction_.reset();
    if (!plan.empty() && plan.front().kind == PrimitiveKind::kPlaceInStorage) {
      ++place_queries_;
      obstruction_ = MotionObstruction{plan.front(), {}, {}};
      return 0;
    }
    return inner_.simulate(plan, state);
  }
  std::size_t attempts() const override { return inner_.attempts(); }
  double seconds() const override { return inner_.seconds(); }
  std::optional<MotionObstruction> lastObstruction() const override { return obstruction_; }
  int placeQueries() const { return place_queries_; }

 private:
  SymbolicMotionPlanner inner_{2};
  std::optional<MotionObstruction> obstruction_;
  int place_queries_ = 0;
};

// The symbolic world, except that a place into storage fails and changes nothing (the geometric
// place that cannot start, executed as the second action of a transition).
class NoPlaceWorld final : public ClutterWorld {
 public:
  explicit NoPlaceWorld(const ClutterInstance& instance)
      : inner_(instance, FailureModel::none(), instance.seed) {}
  bool execute(const Primitive& p) override {
    if (p.kind != PrimitiveKind::kPlaceInStorage) return inner_.execute(p);
    ++failed_places_;
    return false;
  }
  const ClutterState& state() const override { return inner_.state(); }
  std::size_t executions() const override { return inner_.executions() + failed_places_; }
  std::size_t failures() const override { return inner_.failures() + failed_places_; }

 private:
  SymbolicClutterWorld inner_;
  std::size_t failed_places_ = 0;
};

TEST(ClutterMotionFailure, AFailureThatTeachesNothingEndsBothLoopsInsteadOfRepeating) {
  // A place without motion, nothing learnable, the configuration unchanged: the knowledge base
  // counts it against the arm like any query without motion, and after kNoMotionTries in this
  // configuration believes the arm cannot move its object from here. TMP-IDAN then grounds no
  // place (its graphs run out of transitions), the PDDL loop learns nothing more and stops: both
  // end unsolved with no_feasible_transition after the same few queries, not at the depth or
  // replan limit.
  const ClutterRunConfig c = testConfig(16, 1, false);
  const ClutterInstance instance = generateClutterInstance(c.instance);
  ASSERT_FALSE(ClutterState(instance).currentBlockingSet().empty());
  const int tries = ClutterKnowledgeBase::kNoMotionTries;
  {
    NoPlaceWorld world(instance);
    ClutterKnowledgeBase kb(instance);
    NoPlaceMotionPlanner planner;
    ClutterIdanInterface tmp(world, kb, planner);
    idan::TmpIdanOptions options;
    options.depth_limit = 200;
    const idan::TmpIdanResult r =
        idan::runTmpIdan(idan::loadGraphSpec(defaultClutterGraphSpec()), tmp, options);
    EXPECT_EQ(r.status, idan::NetworkStatus::kNoFeasibleTransition);
    EXPECT_EQ(planner.placeQueries(), tries);
    EXPECT_LT(r.depth, 20u);
  }
  {
    NoPlaceWorld world(instance);
    ClutterKnowledgeBase kb(instance);
    NoPlaceMotionPlanner planner;
    ClutterProblemWriter writer(kb, "chain", true);
    ClutterActionBinding binding(writer);
    pddl::PddlTampConfig loop;
    loop.max_replans = 200;
    const pddl::PddlTampResult r =
        pddl::runPddlTamp<Primitive>(world, planner, kb, writer, binding, loop);
    EXPECT_EQ(r.status, pddl::PddlTampStatus::kNoFeasibleTransition);
    // The last query is the one whose failure the knowledge base could no longer count.
    EXPECT_EQ(planner.placeQueries(), tries + 1);
  }
}

}  // namespace
}  // namespace tamp::domains::clutter
