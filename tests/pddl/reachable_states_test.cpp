// countReachableStates against known counts (Tower of Hanoi: every one of the 3^n placements of n
// discs is reachable) and against a brute-force enumeration that shares no code with the search
// (sets of atoms, operators applied from their lists), on small clutter tasks with conditional
// effects and without.
#include "tamp/pddl/reachable_states.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/parser.h"

namespace tamp::pddl {
namespace {

using AtomSet = std::vector<bool>;

bool holds(const AtomSet& s, const std::vector<int>& pos, const std::vector<int>& neg) {
  for (int a : pos)
    if (!s[static_cast<std::size_t>(a)]) return false;
  for (int a : neg)
    if (s[static_cast<std::size_t>(a)]) return false;
  return true;
}

std::size_t bruteForceCount(const GroundTask& task) {
  AtomSet init(static_cast<std::size_t>(task.numAtoms()), false);
  for (int a : task.initial()) init[static_cast<std::size_t>(a)] = true;
  std::set<AtomSet> seen{init};
  std::vector<AtomSet> frontier{init};
  while (!frontier.empty()) {
    const AtomSet s = frontier.back();
    frontier.pop_back();
    for (const Operator& op : task.operators()) {
      if (!holds(s, op.precondition, op.negative_precondition)) continue;
      AtomSet next = s;
      for (int d : op.del) next[static_cast<std::size_t>(d)] = false;
      for (const ConditionalEffect& e : op.conditional)
        if (!e.is_add && holds(s, e.condition, e.negative_condition))
          next[static_cast<std::size_t>(e.atom)] = false;
      for (int a : op.add) next[static_cast<std::size_t>(a)] = true;
      for (const ConditionalEffect& e : op.conditional)
        if (e.is_add && holds(s, e.condition, e.negative_condition))
          next[static_cast<std::size_t>(e.atom)] = true;
      if (seen.insert(next).second) frontier.push_back(std::move(next));
    }
  }
  return seen.size();
}

TEST(ReachableStates, HanoiHasThreeToTheNStates) {
  std::int64_t expected = 1;
  for (int discs = 1; discs <= 6; ++discs) {
    expected *= 3;
    const auto t =
        testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(discs));
    EXPECT_EQ(countReachableStates(*t.task, 1'000'000), expected) << discs << " discs";
  }
}

TEST(ReachableStates, AgreeWithBruteForceOnClutterTasks) {
  int nontrivial = 0;
  for (const std::string& encoding : domains::pddl_writers::encodingNames("clutter"))
    for (const std::uint64_t seed : {1u, 4u, 6u}) {
      const auto t = testing::loadTaskFromText(
          readTextFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                       domains::pddl_writers::domainFile("clutter", encoding)),
          domains::writePddlProblem({"clutter", encoding, 8, seed}));
      const std::size_t brute = bruteForceCount(*t.task);
      EXPECT_EQ(countReachableStates(*t.task, 1'000'000), static_cast<std::int64_t>(brute))
          << encoding << " seed " << seed;
      nontrivial += brute > 20 ? 1 : 0;
    }
  EXPECT_GE(nontrivial, 3) << "the tasks should have real state spaces";
}

TEST(ReachableStates, StopAtTheLimit) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(4));
  EXPECT_EQ(countReachableStates(*t.task, 81), 81);
  EXPECT_FALSE(countReachableStates(*t.task, 80).has_value());
  EXPECT_FALSE(countReachableStates(*t.task, 0).has_value());
}

}  // namespace
}  // namespace tamp::pddl
