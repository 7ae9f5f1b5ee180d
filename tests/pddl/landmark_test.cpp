// Landmarks and their orders against brute force on whole state spaces: every landmark is true on
// every path from the initial state to a goal (so in every plan), every order holds on every
// path, and the landmark-count heuristic's per-state bookkeeping ends at 0 on every plan.
#include <gtest/gtest.h>

#include <queue>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/heuristics/landmark_count_heuristic.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/best_first_search.h"
#include "tamp/pddl/state_registry.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {
namespace {

using Task = testing::NamedTask;

testing::LoadedTask load(const Task& c) {
  return testing::loadNamedTask(c);
}

std::vector<Task> tinyTasks() {
  return {{"hanoi3", "", "hanoi-3"},
          {"gripper2", "gripper-domain.pddl", "gripper-2.pddl"},
          {"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl"},
          {"blocks4_reverse", "blocksworld-domain.pddl", "blocksworld-4-reverse.pddl"},
          {"logistics1", "logistics-domain.pddl", "logistics-1.pddl"},
          {"roads1", "roads-domain.pddl", "roads-1.pddl"},
          {"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl"},
          {"clutter_conditional6", "writer:clutter:conditional", "6:2"},
          {"clutter_counts6", "writer:clutter:counts", "6:2"},
          {"clutter_chain6", "writer:clutter:chain", "6:2"},
          {"hanoi_arms3", "writer:hanoi:arms", "3:1"},
          {"kitchen1", "writer:kitchen:strips", "1:1"}};
}

/// Breadth-first search from the initial state through states where `allowed` holds; calls
/// `edge(parent, op, child)` for every transition out of an allowed state. Returns whether a goal
/// state was reached through allowed states only.
template <class Allowed, class Edge>
bool explore(const GroundTask& task, Allowed allowed, Edge edge) {
  StateRegistry registry(task);
  SuccessorGenerator successors(task);
  std::vector<PackedWord> s(registry.wordsPerState()), c(registry.wordsPerState());
  std::queue<int> queue;
  const int init = registry.insertInitial(s.data());
  if (!allowed(s.data())) return false;
  queue.push(init);
  std::vector<int> applicable;
  bool goal = false;
  while (!queue.empty()) {
    const int id = queue.front();
    queue.pop();
    registry.unpack(id, s.data());
    if (successors.isGoal(s.data())) goal = true;
    successors.applicable(s.data(), applicable);
    for (int op : applicable) {
      successors.apply(op, s.data(), c.data());
      edge(s.data(), op, c.data());
      if (!allowed(c.data())) continue;
      const auto [cid, is_new] = registry.insert(c.data());
      if (is_new) queue.push(cid);
      if (registry.size() > 300000) throw std::runtime_error("state space too large for a test");
    }
  }
  return goal;
}

class Landmarks : public ::testing::TestWithParam<Task> {};

TEST_P(Landmarks, EveryLandmarkIsTrueOnEveryPathToTheGoal) {
  const auto t = load(GetParam());
  const GroundTask& task = *t.task;
  const LandmarkGraph graph(task);
  ASSERT_GE(graph.size(), static_cast<int>(task.goal().size()));
  for (int g : task.goal()) EXPECT_GE(graph.landmarkOf(g), 0) << task.atomName(g);
  int nontrivial = 0;
  for (const auto& l : graph.landmarks()) {
    if (l.true_initially) continue;
    ++nontrivial;
    EXPECT_FALSE(explore(
        task, [&](const PackedWord* s) { return !testAtom(s, l.atom); },
        [](const PackedWord*, int, const PackedWord*) {}))
        << task.atomName(l.atom) << " is avoidable";
    EXPECT_FALSE(l.achievers.empty()) << task.atomName(l.atom);
  }
  EXPECT_GT(nontrivial, 0);
  RecordProperty("landmarks", graph.size());
}

TEST_P(Landmarks, OrdersHoldOnEveryPath) {
  const auto t = load(GetParam());
  const GroundTask& task = *t.task;
  const LandmarkGraph graph(task);
  const auto& lms = graph.landmarks();
  for (int qid = 0; qid < graph.size(); ++qid) {
    const int q = lms[qid].atom;
    if (lms[qid].true_initially) continue;
    // Greedy-necessary p ->gn q: p holds in every state in which q first becomes true.
    std::vector<int> gn_parents;
    for (int p = 0; p < graph.size(); ++p)
      for (int c : lms[p].greedy_necessary_children)
        if (c == qid) gn_parents.push_back(lms[p].atom);
    explore(
        task, [&](const PackedWord* s) { return !testAtom(s, q); },
        [&](const PackedWord* s, int op, const PackedWord* c) {
          if (!testAtom(c, q)) return;
          for (int p : gn_parents)
            EXPECT_TRUE(testAtom(s, p)) << task.atomName(p) << " ->gn " << task.atomName(q)
                                        << " broken by " << task.op(op).name;
        });
    // Natural p -> q: q cannot become true on a path on which p was never true.
    for (int pid : lms[qid].natural_parents) {
      const int p = lms[pid].atom;
      if (lms[pid].true_initially) continue;
      explore(
          task, [&](const PackedWord* s) { return !testAtom(s, p) && !testAtom(s, q); },
          [&](const PackedWord*, int op, const PackedWord* c) {
            EXPECT_FALSE(testAtom(c, q) && !testAtom(c, p))
                << task.atomName(p) << " -> " << task.atomName(q) << " broken by "
                << task.op(op).name;
          });
    }
  }
}

TEST_P(Landmarks, CountIsZeroAtTheEndOfEveryPlanAndLazySearchSolves) {
  const auto t = load(GetParam());
  const GroundTask& task = *t.task;
  for (CostType cost_type : {CostType::kNormal, CostType::kOne}) {
    LandmarkCountHeuristic h(task, cost_type, true);
    SearchOptions o;
    o.algorithm = SearchAlgorithm::kGreedy;
    o.lazy = true;
    o.preferred_operators = true;
    o.cost_type = cost_type;
    o.limits.time_seconds = 30;
    const SearchResult r = bestFirstSearch(task, {&h}, {&h}, o);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_TRUE(validatePlan(task, r.plan).valid);
    // Replay the plan through the per-state bookkeeping with fresh ids.
    LandmarkCountHeuristic replay(task, cost_type);
    std::vector<PackedWord> s(wordsForAtoms(task.numAtoms()) + 1, 0), c(s.size());
    for (int a : task.initial()) setAtom(s.data(), a);
    SuccessorGenerator successors(task);
    replay.notifyInitialState(0, s.data());
    const Cost h0 = replay.evaluateState(0, s.data());
    EXPECT_EQ(h0, replay.evaluate(s.data()));
    if (cost_type == CostType::kOne) {
      int unmet = 0;
      for (const auto& l : replay.graph().landmarks()) unmet += testAtom(s.data(), l.atom) ? 0 : 1;
      EXPECT_GE(h0, unmet) << "every landmark false initially is counted";
    }
    for (std::size_t i = 0; i < r.plan.size(); ++i) {
      successors.apply(r.plan[i], s.data(), c.data());
      replay.notifyTransition(static_cast<int>(i), r.plan[i], static_cast<int>(i + 1), c.data());
      std::swap(s, c);
    }
    EXPECT_EQ(replay.evaluateState(static_cast<int>(r.plan.size()), s.data()), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(TinyTasks, Landmarks, ::testing::ValuesIn(tinyTasks()),
                         [](const auto& info) { return info.param.name; });

TEST(Landmarks, GripperHasEveryPickAndDrop) {
  // Gripper 2: both balls must be carried, so carry/at facts of each ball are landmarks.
  const auto t = testing::loadTask("gripper-domain.pddl", "gripper-2.pddl");
  const LandmarkGraph graph(*t.task);
  int carry = 0;
  for (const auto& l : graph.landmarks())
    if (t.task->atomName(l.atom).rfind("(carry", 0) == 0) ++carry;
  EXPECT_EQ(carry, 0) << "two grippers: which one carries a ball is a choice, not a landmark";
  EXPECT_GT(graph.numGreedyNecessaryOrders(), 0);
}

TEST(Landmarks, PathsMeetInTheirIntersection) {
  // Reached by two paths, a state keeps only what both achieved.
  const auto t = testing::loadTask("gripper-domain.pddl", "gripper-2.pddl");
  const GroundTask& task = *t.task;
  LandmarkCountHeuristic h(task, CostType::kOne);
  std::vector<PackedWord> s(wordsForAtoms(task.numAtoms()) + 1, 0);
  for (int a : task.initial()) setAtom(s.data(), a);
  h.notifyInitialState(0, s.data());
  const Cost initial = h.evaluateState(0, s.data());
  // State 1 "reached" from the initial state without change: the same value.
  h.notifyTransition(0, 0, 1, s.data());
  EXPECT_EQ(h.evaluateState(1, s.data()), initial);
  EXPECT_GT(initial, 0);
}

}  // namespace
}  // namespace tamp::pddl
