// The multi_clutter knowledge base learning from the motion level, on a hand-built plane: what a
// grasp without a way in met becomes obstacles of (robot, object) in the KB's relation only, with
// the rules of multi_clutter_knowledge_base.h (targets, known obstacles and cycles not learnt,
// a cycle broken when the geometry found the neighbour graspable, a grasp with nothing to learn
// noted as without a way in until something moves), and the grounding follows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "scripted_obstruction.h"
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

bool contains(const std::vector<ObjectId>& v, ObjectId o) {
  return std::find(v.begin(), v.end(), o) != v.end();
}

// robot1 at the origin looking up the y axis, robot2 too far to reach anything. x, an object to
// re-arrange, at (0, 0.5); c straight in front of it (its only obstacle in the plane); a and b
// beside it, 7 cm off, a hair farther from the base than x, so the plane does not count them for
// x, while x, within the enlargement of their triangles and nearer the base, is an obstacle of
// each; t a target (never an obstacle); h off to the side and nearer the base, which waits for
// nothing.
enum : ObjectId { kX, kC, kA, kB, kT, kH };

MultiClutterScene besideTheTarget() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  const std::vector<Point> centres = {{0, 0.5},     {0, 0.4},   {0.07, 0.5},
                                      {-0.07, 0.5}, {0.4, 0.1}, {0.3, 0.1}};
  for (std::size_t i = 0; i < centres.size(); ++i)
    s.objects.push_back({"o" + std::to_string(i + 1), centres[i], 0.03, i == kT});
  s.targets = {kT};
  return s;
}

GraspObstruction graspOfX(std::vector<ObjectId> in_the_way, std::vector<ObjectId> graspable = {}) {
  return {{Primitive::Kind::kGrasp, kX, 0}, std::move(in_the_way), std::move(graspable), {}, {}};
}

TEST(MultiClutterKnowledgeBase, WhatTheHandMetBecomesObstaclesOfTheGrasp) {
  const MultiClutterInstance instance(besideTheTarget());
  // The plane as described above.
  ASSERT_EQ(*instance.obstacles(0, kX), (std::vector<ObjectId>{kC}));
  ASSERT_TRUE(contains(*instance.blockingClosure(0, kA), kX));
  ASSERT_TRUE(contains(*instance.blockingClosure(0, kB), kX));
  ASSERT_FALSE(contains(*instance.blockingClosure(0, kH), kX));

  MultiClutterKnowledgeBase kb(instance);
  // Nothing movable in the way: the grasp is noted as without a way in here, once.
  EXPECT_FALSE(kb.noWayIn(0, kX));
  EXPECT_TRUE(kb.learn(graspOfX({})));
  EXPECT_TRUE(kb.noWayIn(0, kX));
  EXPECT_FALSE(kb.noWayIn(1, kX));
  EXPECT_FALSE(kb.learn(graspOfX({})));
  EXPECT_EQ(kb.noMotionNoted(), 1u);
  // c is known already, t is a target, b would close a cycle and was not found graspable.
  EXPECT_FALSE(kb.learn(graspOfX({kC, kT, kB})));
  EXPECT_EQ(kb.learnedBlockers(), 0u);

  // h waits for nothing of x's; a waits for x, but the geometry found a way in to it: what a
  // waits for is dropped and a goes first.
  EXPECT_TRUE(kb.learn(graspOfX({kA, kB, kH}, {kA})));
  EXPECT_EQ(kb.learnedBlockers(), 2u);
  EXPECT_EQ(*kb.instance().obstacles(0, kX), (std::vector<ObjectId>{kC, kA, kH}));
  EXPECT_TRUE(kb.instance().obstacles(0, kA)->empty());
  EXPECT_EQ(kb.droppedBlockers(), instance.obstacles(0, kA)->size());
  EXPECT_FALSE(contains(*kb.instance().obstacles(0, kX), kB));
  // The world's relation is the plane's.
  EXPECT_EQ(*instance.obstacles(0, kX), (std::vector<ObjectId>{kC}));
  EXPECT_FALSE(kb.learn(graspOfX({kA, kH}, {kA})));  // known now

  // What must leave before robot1 grasps x: the learnt obstacles too, nearest the robot first.
  SymbolicMultiClutterWorld world(instance, clutter::FailureModel::none(), 1);
  EXPECT_EQ(kb.ground("blocking_object_closest_to_robot", 0, kX), kH);
  ASSERT_TRUE(world.execute({Primitive::Kind::kGrasp, kC, 0}));
  ASSERT_TRUE(world.execute({Primitive::Kind::kStore, kC, 0}));
  kb.perceive(world.state());
  EXPECT_FALSE(kb.noWayIn(0, kX));  // something moved
  EXPECT_TRUE(world.state().isFree(0, kX));
  EXPECT_FALSE(kb.state().isFree(0, kX));  // perceived over the KB's relation
  EXPECT_EQ(kb.blockingSet(0, kX), (std::vector<ObjectId>{kA, kH}));
  EXPECT_EQ(kb.ground("blocking_object_closest_to_robot", 0, kX), kH);
  // An object off the table is not learnt: h has no way in here, and the next one is grounded.
  EXPECT_TRUE(kb.learn({{Primitive::Kind::kGrasp, kH, 0}, {kC}, {}, {}, {}}));
  EXPECT_EQ(kb.learnedBlockers(), 2u);
  EXPECT_TRUE(kb.noWayIn(0, kH));
  EXPECT_EQ(kb.ground("blocking_object_closest_to_robot", 0, kX), kA);
}

// a waits for x in the plane; the hand reaching for x meets a, which has no way in now. When the
// motion level finds x and h in a's own way, the cycle stays (x is not learnt) and h is learnt as
// an obstacle of a; when it finds only h there, the plane's a-waits-for-x is refuted: a's
// obstacles become h, a goes before x, h before a.
TEST(MultiClutterKnowledgeBase, WhatIsInTheNeighboursOwnWayRefutesACycle) {
  const MultiClutterInstance instance(besideTheTarget());
  ASSERT_TRUE(contains(*instance.blockingClosure(0, kA), kX));
  ASSERT_FALSE(contains(*instance.obstacles(0, kA), kH));
  MultiClutterKnowledgeBase kb(instance);
  EXPECT_TRUE(kb.learn({{Primitive::Kind::kGrasp, kX, 0}, {kA}, {}, {{kA, {kX, kH}}}, {}}));
  EXPECT_TRUE(kb.noWayIn(0, kX));  // nothing learnt for x
  EXPECT_FALSE(contains(*kb.instance().obstacles(0, kX), kA));
  EXPECT_TRUE(contains(*kb.instance().obstacles(0, kA), kH));
  EXPECT_TRUE(contains(*kb.instance().blockingClosure(0, kA), kX));
  EXPECT_EQ(kb.learnedBlockers(), 1u);
  const std::size_t a_waits_for = kb.instance().obstacles(0, kA)->size();
  EXPECT_TRUE(kb.learn({{Primitive::Kind::kGrasp, kX, 0}, {kA}, {}, {{kA, {kH}}}, {}}));
  EXPECT_EQ(*kb.instance().obstacles(0, kA), std::vector<ObjectId>{kH});
  EXPECT_TRUE(contains(*kb.instance().obstacles(0, kX), kA));
  EXPECT_EQ(kb.droppedBlockers(), a_waits_for);
  EXPECT_EQ(kb.learnedBlockers(), 3u);  // then h of a again, and a of x
  const std::vector<ObjectId> order = kb.blockingSet(0, kX);
  const auto at = [&](ObjectId o) { return std::find(order.begin(), order.end(), o); };
  ASSERT_NE(at(kA), order.end());
  EXPECT_LT(at(kH), at(kA));
}

// The motion level finds no way in to x, nothing learnable in its way, and a way in now to a,
// which waits for x in the plane: the geometry refutes what a waits for, a's obstacles are
// dropped and a is the object grounded next.
TEST(MultiClutterKnowledgeBase, AnObjectWithAWayInNowWaitsForNothing) {
  const MultiClutterInstance instance(besideTheTarget());
  ASSERT_FALSE(instance.obstacles(0, kA)->empty());
  MultiClutterKnowledgeBase kb(instance);
  EXPECT_TRUE(kb.learn({{Primitive::Kind::kGrasp, kX, 0}, {}, {}, {}, {kA}}));
  EXPECT_TRUE(kb.noWayIn(0, kX));
  EXPECT_TRUE(kb.instance().obstacles(0, kA)->empty());
  EXPECT_EQ(kb.droppedBlockers(), instance.obstacles(0, kA)->size());
  EXPECT_TRUE(kb.state().isFree(0, kA));
}

// robot1 at the origin looking up the y axis, robot2 too far to reach anything; the target t
// 50 cm ahead and x straight in front of it, its only obstacle in the plane.
enum : ObjectId { kTarget, kInFront };

MultiClutterScene xInFrontOfTheTarget() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  s.objects = {{"o1", {0, 0.5}, 0.03, true}, {"o2", {0, 0.4}, 0.03, false}};
  s.targets = {kTarget};
  return s;
}

// Executes as the geometric world does, reading only the hands' and the objects' places (the
// simulator, not the plane, says whether a way is clear); every execution succeeds.
class PlacesOnlyWorld final : public MultiClutterWorld {
 public:
  explicit PlacesOnlyWorld(const MultiClutterInstance& instance)
      : MultiClutterWorld(instance.numRobots()), state_(instance) {}
  bool execute(const Primitive& p) override {
    if (!state_.possible(p)) throw std::logic_error("a primitive that is not possible");
    state_.apply(p);
    executed(p, true, false);
    return true;
  }
  const MultiClutterState& state() const override { return state_; }

 private:
  MultiClutterState state_;
};

// robot1's hand, reaching for x, meets the target beside it, which robot1 has a way in to as
// things stand.
ScriptedObstruction theHandMeetsTheTarget() {
  return ScriptedObstruction(
      2, {{Primitive::Kind::kGrasp, kInFront, 0}, {kTarget}, {kTarget}, {}, {}});
}

// A target the hand meets is never learnt as an obstacle, but when it waits for the object
// reached for and has a way in now, what it waits for is dropped: both loops grasp it next and
// leave x where it stands.
TEST(MultiClutterKnowledgeBase, ATargetInTheWayWithAWayInIsGraspedFirst) {
  const MultiClutterInstance instance(xInFrontOfTheTarget());
  ASSERT_EQ(*instance.obstacles(0, kTarget), std::vector<ObjectId>{kInFront});
  {
    PlacesOnlyWorld world(instance);
    MultiClutterKnowledgeBase kb(instance);
    ScriptedObstruction motion = theHandMeetsTheTarget();
    MultiClutterIdanInterface tmp(world, kb, motion, 0);
    tmp.setTarget(kTarget);
    idan::TaskPlanner planner(idan::loadGraphSpec(defaultMultiClutterGraphSpec()), {});
    EXPECT_EQ(idan::runTmpIdan(planner, tmp).status, idan::NetworkStatus::kSolved);
    EXPECT_EQ(world.state().location(kTarget).kind, Location::Kind::kRetrieved);
    EXPECT_TRUE(world.state().onTable(kInFront));
    EXPECT_EQ(kb.droppedBlockers(), 1u);
    EXPECT_EQ(kb.learnedBlockers(), 0u);
    EXPECT_TRUE(kb.instance().obstacles(0, kTarget)->empty());
  }
  {
    PlacesOnlyWorld world(instance);
    MultiClutterKnowledgeBase kb(instance);
    ScriptedObstruction motion = theHandMeetsTheTarget();
    MultiClutterProblemWriter writer(kb);
    std::vector<std::string> problems;
    writer.keepProblems(&problems);
    writer.focus(0, {kTarget});
    MultiClutterActionBinding binding(writer, instance);
    pddl::PddlTampConfig loop;
    loop.solve = parseMultiClutterPddlPlanner("gbfs-ff")->pddl.solveConfig();
    EXPECT_EQ(pddl::runPddlTamp<Primitive>(world, motion, kb, writer, binding, loop).status,
              pddl::PddlTampStatus::kSolved);
    EXPECT_EQ(world.state().location(kTarget).kind, Location::Kind::kHand);
    EXPECT_TRUE(world.state().onTable(kInFront));
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_NE(problems.front().find("(blocks robot1 o2 o1)"), std::string::npos);
    EXPECT_EQ(problems.back().find("(blocks robot1 o2 o1)"), std::string::npos);
  }
}

}  // namespace
}  // namespace tamp::domains::multi_clutter
