#include "tamp/pddl/state_packer.h"

#include <gtest/gtest.h>

#include <set>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/mutex_groups.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {
namespace {

using State = std::vector<PackedWord>;

/// Every reachable state (one bit per atom), by breadth-first search with a std::set: neither
/// the registry nor the packer under test is involved.
std::vector<State> reachableStates(const GroundTask& task, std::size_t max_states = 200000) {
  const SuccessorGenerator successors(task);
  State init(successors.words(), 0);
  for (int a : task.initial()) setAtom(init.data(), a);
  std::set<State> seen{init};
  std::vector<State> order{init};
  std::vector<int> applicable;
  State child(successors.words());
  for (std::size_t i = 0; i < order.size(); ++i) {
    successors.applicable(order[i].data(), applicable);
    for (int op : applicable) {
      successors.apply(op, order[i].data(), child.data());
      if (seen.insert(child).second) order.push_back(child);
    }
    if (order.size() > max_states) throw std::runtime_error("state space too large for a test");
  }
  return order;
}

/// Round trip on every reachable state: if a group were not really "at most one" (or
/// "exactly one"), some state would have two (or none) of its atoms true, and
/// unpack(pack(s)) would differ from s.
void expectRoundTrip(const GroundTask& task, const std::string& what) {
  const StatePacker packer(task);
  std::vector<PackedWord> packed(packer.packedWords()), back(packer.unpackedWords());
  std::set<std::vector<PackedWord>> distinct;
  const auto states = reachableStates(task);
  for (const State& s : states) {
    packer.pack(s.data(), packed.data());
    packer.unpack(packed.data(), back.data());
    ASSERT_EQ(back, s) << what;
    distinct.insert(packed);
  }
  EXPECT_EQ(distinct.size(), states.size()) << what;
}

/// Every group the synthesis finds holds in every reachable state (checked on the states, not by
/// the inductive argument the synthesis used).
void expectGroupsHold(const GroundTask& task, const std::string& what) {
  const auto groups = findMutexGroups(task);
  const auto states = reachableStates(task);
  for (const MutexGroup& g : groups) {
    for (const State& s : states) {
      int true_atoms = 0;
      for (int a : g.atoms) true_atoms += testAtom(s.data(), a) ? 1 : 0;
      ASSERT_LE(true_atoms, 1) << what << ": group of " << task.atomName(g.atoms[0]);
      if (g.exactly_one) {
        ASSERT_EQ(true_atoms, 1) << what << ": exactly-one group of " << task.atomName(g.atoms[0]);
      }
    }
  }
}

std::vector<int> atoms(const GroundTask& task, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    const int a = task.findAtom(n);
    EXPECT_GE(a, 0) << n;
    out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MutexGroups, TheVerifierAcceptsInvariantsAndRejectsTheRest) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(3));
  const GroundTask& task = *t.task;
  // Where d1 lies, and what lies on peg1 (or nothing: clear): exactly one each.
  const auto where =
      atoms(task, {"(on d1 d2)", "(on d1 d3)", "(on d1 peg1)", "(on d1 peg2)", "(on d1 peg3)"});
  const auto top = atoms(task, {"(clear peg1)", "(on d1 peg1)", "(on d2 peg1)", "(on d3 peg1)"});
  EXPECT_TRUE(isInductiveExactlyOne(task, where));
  EXPECT_TRUE(isInductiveExactlyOne(task, top));
  // Without clear, what lies on peg1 is at most one (a move onto peg1 consumes (clear peg1),
  // outside the group): not inductive as a group of its own.
  EXPECT_FALSE(
      isInductiveAtMostOne(task, atoms(task, {"(on d1 peg1)", "(on d2 peg1)", "(on d3 peg1)"})));
  // Two discs' positions and the clear atoms are not mutex at all.
  EXPECT_FALSE(
      isInductiveAtMostOne(task, atoms(task, {"(on d1 peg1)", "(on d2 peg2)", "(on d2 peg3)"})));
  EXPECT_FALSE(
      isInductiveAtMostOne(task, atoms(task, {"(clear peg2)", "(clear peg3)", "(clear d1)"})));
  // An initial state with two of the atoms true is rejected at once.
  EXPECT_FALSE(isInductiveAtMostOne(task, atoms(task, {"(clear peg2)", "(on d1 d2)"})));
}

TEST(MutexGroups, AnOperatorThatAddsWithoutConsumingBreaksTheGroup) {
  // `teleport` adds (at ?o ?to) without deleting where ?o was: (at o *) is not mutex here, while
  // the same predicate is in the task without `teleport`.
  const std::string domain =
      "(define (domain d) (:requirements :strips) (:predicates (at ?o ?p) (place ?p) (obj ?o) "
      "(link ?a ?b))"
      " (:action move :parameters (?o ?a ?b) :precondition (and (obj ?o) (link ?a ?b) (at ?o ?a))"
      "  :effect (and (at ?o ?b) (not (at ?o ?a))))%s)";
  const std::string teleport =
      " (:action teleport :parameters (?o ?b) :precondition (and (obj ?o) (place ?b)) :effect (at "
      "?o ?b))";
  const std::string problem =
      "(define (problem p) (:domain d) (:objects o a b c) (:init (obj o) (place a) (place b) "
      "(place c)"
      " (link a b) (link b c) (link c a) (at o a)) (:goal (at o c)))";
  auto with = [&](const std::string& extra) {
    std::string text = domain;
    text.replace(text.find("%s"), 2, extra);
    return testing::loadTaskFromText(text, problem);
  };
  const auto plain = with("");
  const auto broken = with(teleport);
  const auto where = atoms(*plain.task, {"(at o a)", "(at o b)", "(at o c)"});
  EXPECT_TRUE(isInductiveExactlyOne(*plain.task, where));
  EXPECT_EQ(StatePacker(*plain.task).packedBits(), 2);
  EXPECT_FALSE(isInductiveAtMostOne(*broken.task,
                                    atoms(*broken.task, {"(at o a)", "(at o b)", "(at o c)"})));
  EXPECT_TRUE(findMutexGroups(*broken.task).empty());
  EXPECT_EQ(StatePacker(*broken.task).packedBits(), 3);
  expectRoundTrip(*plain.task, "plain");
  expectRoundTrip(*broken.task, "teleport");
}

TEST(StatePacker, PacksHanoiByWhatLiesOnEachPlace) {
  // Two overlapping families: where each disc lies, and what lies on each peg / disc (or clear).
  // The second covers every atom: pegs 5 values (3 bits each), d4..d2 4, 3, 2 values (2, 2, 1
  // bits) and (clear d1), never false but a fluent, one bit: 15 bits; one bit per atom: 25.
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(4));
  const StatePacker packer(*t.task);
  EXPECT_EQ(t.task->numAtoms(), 18 + 7);
  EXPECT_EQ(packer.packedBits(), 15);
  EXPECT_EQ(packer.packedWords(), 1);
  EXPECT_EQ(packer.atomsInGroups(), 25 - 1);  // (clear d1) alone
  const auto top = atoms(
      *t.task, {"(clear peg1)", "(on d1 peg1)", "(on d2 peg1)", "(on d3 peg1)", "(on d4 peg1)"});
  const auto groups = packer.groups();
  EXPECT_NE(std::find(groups.begin(), groups.end(), top), groups.end());
  expectRoundTrip(*t.task, "hanoi 4");
}

TEST(StatePacker, HanoiEightFitsOneWord) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(8));
  EXPECT_EQ(StatePacker(*t.task).packedWords(), 1);  // 30 bits; one bit per atom: 63
}

TEST(StatePacker, TwoArmHanoiMergesHeldDiscsWithTheirPlaces) {
  const auto t = testing::loadWrittenTask("hanoi", "arms", 3, 1);
  const auto groups = findMutexGroups(*t.task);
  // What an arm holds, or that it is free (exactly one).
  const auto arm = atoms(
      *t.task, {"(free left)", "(holding left d1)", "(holding left d2)", "(holding left d3)"});
  const bool found = std::any_of(groups.begin(), groups.end(), [&](const MutexGroup& g) {
    return g.atoms == arm && g.exactly_one;
  });
  EXPECT_TRUE(found);
  expectGroupsHold(*t.task, "hanoi arms 3");
  expectRoundTrip(*t.task, "hanoi arms 3");
}

TEST(StatePacker, RoundTripsOnEveryReachableStateOfTheTestTasks) {
  for (const auto& [d, p] : std::vector<std::pair<std::string, std::string>>{
           {"gripper-domain.pddl", "gripper-4.pddl"},
           {"blocksworld-domain.pddl", "blocksworld-4-reverse.pddl"},
           {"logistics-domain.pddl", "logistics-2.pddl"},
           {"briefcase-domain.pddl", "briefcase-2.pddl"},
           {"roads-domain.pddl", "roads-1.pddl"}}) {
    const auto t = testing::loadTask(d, p);
    expectGroupsHold(*t.task, p);
    expectRoundTrip(*t.task, p);
    EXPECT_LT(StatePacker(*t.task).packedBits(), t.task->numAtoms()) << p;
  }
}

TEST(StatePacker, RoundTripsOnTheTestbedEncodings) {
  for (const auto& [domain, size] : std::vector<std::pair<std::string, int>>{
           {"clutter", 8}, {"hanoi", 3}, {"kitchen", 1}, {"multi_clutter", 6}})
    for (const std::string& encoding : domains::pddl_writers::encodingNames(domain)) {
      const auto t = testing::loadWrittenTask(domain, encoding, size, 2);
      const StatePacker packer(*t.task);
      EXPECT_GT(packer.atomsInGroups(), 0) << domain << " " << encoding;
      EXPECT_LT(packer.packedBits(), t.task->numAtoms()) << domain << " " << encoding;
      expectGroupsHold(*t.task, domain + " " + encoding);
      expectRoundTrip(*t.task, domain + " " + encoding);
    }
}

TEST(MutexGroups, TheTaskKeepsTheGroupsItFoundAndItsCopiesShareThem) {
  const auto t = testing::loadWrittenTask("hanoi", "arms", 3, 1);
  const std::vector<MutexGroup> found = findMutexGroups(*t.task);
  ASSERT_FALSE(found.empty());
  const std::vector<MutexGroup>& kept = t.task->mutexGroups();
  ASSERT_EQ(kept.size(), found.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(kept[i].atoms, found[i].atoms);
    EXPECT_EQ(kept[i].exactly_one, found[i].exactly_one);
  }
  EXPECT_EQ(&t.task->mutexGroups(), &kept);  // found once
  const GroundTask copy = *t.task;
  EXPECT_EQ(&copy.mutexGroups(), &kept);
}

}  // namespace
}  // namespace tamp::pddl
