// Both multi_clutter loops learn from executions that found no motion, the same way
// (execution_failures.h): a primitive whose execution fails for want of a motion, every time, is
// tried ExecutionFailures::kTries times in that configuration and then no more, by TMP-IDAN (the
// grounding leaves it out) and by the PDDL loop (the problem written next says it); a failure the
// failure model drew (an actuation error) teaches nothing.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tamp/domains/execution_failures.h"
#include "tamp/domains/multi_clutter/multi_clutter_action_binding.h"
#include "tamp/domains/multi_clutter/multi_clutter_idan_interface.h"
#include "tamp/domains/multi_clutter/multi_clutter_knowledge_base.h"
#include "tamp/domains/multi_clutter/multi_clutter_problem_writer.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains::multi_clutter {
namespace {

// robot1 at the origin looking up the y axis, robot2 too far to reach anything; the target t
// 50 cm ahead, b straight in front of it (its only obstacle).
enum : ObjectId { kT, kB };

MultiClutterScene bInFrontOfTheTarget() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  s.objects = {{"o1", {0, 0.5}, 0.03, true}, {"o2", {0, 0.4}, 0.03, false}};
  s.targets = {kT};
  return s;
}

bool same(const Primitive& a, const Primitive& b) {
  return a.kind == b.kind && a.object == b.object && a.robot == b.robot;
}

// The symbolic world without failure draws, except that `blocked` never has a motion: every
// execution of it fails for want of one.
class WithoutMotionFor final : public MultiClutterWorld {
 public:
  WithoutMotionFor(const MultiClutterInstance& instance, Primitive blocked)
      : MultiClutterWorld(instance.numRobots()), state_(instance), blocked_(blocked) {}
  bool execute(const Primitive& p) override {
    if (!state_.applicable(p)) throw std::logic_error("a primitive that does not apply");
    const bool fails = same(p, blocked_);
    if (fails)
      ++tries;
    else
      state_.apply(p);
    executed(p, !fails, false);
    return !fails;
  }
  const MultiClutterState& state() const override { return state_; }
  int tries = 0;  ///< executions of `blocked`

 private:
  MultiClutterState state_;
  Primitive blocked_;
};

constexpr int kOneCandidate = 1;  // every failed execution ends the transition or the plan

idan::TmpIdanResult runIdan(MultiClutterWorld& world, MultiClutterKnowledgeBase& kb) {
  SymbolicMultiClutterMotionPlanner motion(2, kOneCandidate);
  MultiClutterIdanInterface tmp(world, kb, motion, 0);
  tmp.setTarget(kT);
  idan::TaskPlanner planner(idan::loadGraphSpec(defaultMultiClutterGraphSpec()), {});
  return idan::runTmpIdan(planner, tmp);
}

pddl::PddlTampResult runPddl(MultiClutterWorld& world, MultiClutterKnowledgeBase& kb,
                             std::vector<std::string>& problems) {
  SymbolicMultiClutterMotionPlanner motion(2, kOneCandidate);
  MultiClutterProblemWriter writer(kb);
  writer.keepProblems(&problems);
  writer.focus(0, {kT});  // robot1 alone, as +alloc's problem of its task
  MultiClutterActionBinding binding(writer, kb.instance());
  pddl::PddlTampConfig loop;
  loop.solve = parseMultiClutterPddlPlanner("gbfs-ff")->pddl.solveConfig();
  return pddl::runPddlTamp<Primitive>(world, motion, kb, writer, binding, loop);
}

TEST(MultiClutterExecutionLearning, TheScene) {
  const MultiClutterInstance instance(bInFrontOfTheTarget());
  EXPECT_EQ(*instance.obstacles(0, kT), std::vector<ObjectId>{kB});
  EXPECT_FALSE(instance.reachable(1, kT));
  EXPECT_TRUE(instance.reachable(0, kB));
}

// robot1's grasp of b never has a motion: both loops try it ExecutionFailures::kTries times, then
// believe robot1 has no way in to b here and, b being the only way to the target, end.
TEST(MultiClutterExecutionLearning, AGraspWithoutMotionIsTriedTheStatedNumberOfTimes) {
  const MultiClutterInstance instance(bInFrontOfTheTarget());
  const Primitive grasp_b{Primitive::Kind::kGrasp, kB, 0};
  {
    WithoutMotionFor world(instance, grasp_b);
    MultiClutterKnowledgeBase kb(instance);
    kb.learnFromExecutions(world);
    const idan::TmpIdanResult res = runIdan(world, kb);
    EXPECT_EQ(res.status, idan::NetworkStatus::kNoFeasibleTransition);
    EXPECT_EQ(world.tries, ExecutionFailures::kTries);
    EXPECT_TRUE(kb.noWayIn(0, kB));
    EXPECT_EQ(kb.learnedFromExecutions(), 1u);
  }
  {
    WithoutMotionFor world(instance, grasp_b);
    MultiClutterKnowledgeBase kb(instance);
    kb.learnFromExecutions(world);
    std::vector<std::string> problems;
    const pddl::PddlTampResult res = runPddl(world, kb, problems);
    EXPECT_EQ(res.status, pddl::PddlTampStatus::kUnsolvable);
    EXPECT_EQ(world.tries, ExecutionFailures::kTries);
    // A plan per try, and the problem after them without robot1's reach of b (o2).
    EXPECT_EQ(res.plans, static_cast<std::size_t>(ExecutionFailures::kTries) + 1);
    ASSERT_EQ(problems.size(), res.plans);
    EXPECT_NE(problems.front().find("(reach robot1 o2)"), std::string::npos);
    EXPECT_EQ(problems.back().find("(reach robot1 o2)"), std::string::npos);
  }
}

// robot1 holds b and storing it never has a motion: both loops try ExecutionFailures::kTries times,
// then believe robot1 cannot put b down here; with b in its hand it can do nothing else, so they
// end.
TEST(MultiClutterExecutionLearning, AStoreWithoutMotionIsTriedTheStatedNumberOfTimes) {
  const MultiClutterInstance instance(bInFrontOfTheTarget());
  const Primitive store_b{Primitive::Kind::kStore, kB, 0};
  {
    WithoutMotionFor world(instance, store_b);
    MultiClutterKnowledgeBase kb(instance);
    kb.learnFromExecutions(world);
    const idan::TmpIdanResult res = runIdan(world, kb);
    EXPECT_EQ(res.status, idan::NetworkStatus::kNoFeasibleTransition);
    EXPECT_EQ(world.tries, ExecutionFailures::kTries);
    EXPECT_TRUE(kb.placeBlocked(0));
    EXPECT_FALSE(kb.placeBlocked(1));
  }
  {
    WithoutMotionFor world(instance, store_b);
    MultiClutterKnowledgeBase kb(instance);
    kb.learnFromExecutions(world);
    std::vector<std::string> problems;
    const pddl::PddlTampResult res = runPddl(world, kb, problems);
    EXPECT_EQ(res.status, pddl::PddlTampStatus::kUnsolvable);
    EXPECT_EQ(world.tries, ExecutionFailures::kTries);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.front().find("place-blocked"), std::string::npos);
    EXPECT_NE(problems.back().find("(holding robot1 o2)"), std::string::npos);
    EXPECT_NE(problems.back().find("(place-blocked robot1)"), std::string::npos);
    // Once something moves the belief is gone: another configuration may have the motion.
    MultiClutterState moved = kb.state();
    moved.apply(store_b);  // as if it had been stored after all
    kb.perceive(moved);
    EXPECT_FALSE(kb.placeBlocked(0));
  }
}

// An actuation error the failure model drew says nothing about the motion: the symbolic world's
// grasps all fail by the model here, and the knowledge base learns nothing from them.
TEST(MultiClutterExecutionLearning, DrawnFailuresTeachNothing) {
  const MultiClutterInstance instance(bInFrontOfTheTarget());
  clutter::FailureModel always;
  always.grasp = 1.0;
  SymbolicMultiClutterWorld world(instance, always, 1);
  MultiClutterKnowledgeBase kb(instance);
  kb.learnFromExecutions(world);
  for (int i = 0; i < 2 * ExecutionFailures::kTries; ++i) {
    EXPECT_FALSE(world.execute({Primitive::Kind::kGrasp, kB, 0}));
    EXPECT_TRUE(world.lastFailureDrawn());
  }
  EXPECT_FALSE(kb.noWayIn(0, kB));
  EXPECT_EQ(kb.learnedFromExecutions(), 0u);
}

}  // namespace
}  // namespace tamp::domains::multi_clutter
