#include "tamp/pddl/grounder.h"

#include <gtest/gtest.h>

#include <set>

#include "pddl_test_util.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

using testing::loadTask;
using testing::loadTaskFromText;

TEST(Grounder, CompilesStaticAtomsAway) {
  const auto t = loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(3));
  const GroundTask& task = *t.task;
  for (int a = 0; a < task.numAtoms(); ++a)
    EXPECT_EQ(task.atomName(a).find("smaller"), std::string::npos);
  EXPECT_EQ(task.stats().static_atoms, 3 * 3 + 3);  // discs below pegs + discs below discs
  // Relaxed-reachable moves: a disc from any of its supports (pegs, larger discs) to any: d1 has
  // 5 supports, d2 has 4, d3 has 3. from == to survives relaxed reachability (as in Fast
  // Downward; on(d,x) and clear(x) are mutex, so it never applies): 25 + 16 + 9.
  EXPECT_EQ(task.numOperators(), 50);
  EXPECT_EQ(task.findAtom("(on d1 d2)") >= 0, true);
  EXPECT_EQ(task.findAtom("(on d2 d1)"), -1);  // unreachable: a larger disc on a smaller one
}

TEST(Grounder, GroundsTypedGripperExactly) {
  const auto t = loadTask("gripper-domain.pddl", "gripper-2.pddl");
  EXPECT_EQ(t.task->numAtoms(), 2 + 4 + 2 + 4);
  EXPECT_EQ(t.task->numOperators(), 4 + 8 + 8);
  EXPECT_TRUE(t.task->unitCost());
}

TEST(Grounder, EvaluatesEqualityAndCostFunctions) {
  const auto t = loadTask("roads-domain.pddl", "roads-1.pddl");
  const GroundTask& task = *t.task;
  EXPECT_FALSE(task.unitCost());
  ASSERT_EQ(task.numOperators(), 5);
  const int ad = task.findOperator("(drive a d)");
  ASSERT_GE(ad, 0);
  EXPECT_EQ(task.op(ad).cost, 10);
  EXPECT_EQ(task.op(task.findOperator("(drive c d)")).cost, 1);
  EXPECT_EQ(task.op(ad).negative_precondition.size(), 1u);  // (not (visited d))
}

TEST(Grounder, KeepsConditionalEffectsPerQuantifiedObject) {
  const auto t = loadTask("briefcase-domain.pddl", "briefcase-1.pddl");
  const GroundTask& task = *t.task;
  EXPECT_TRUE(task.hasConditionalEffects());
  const int move = task.findOperator("(move-briefcase home office)");
  ASSERT_GE(move, 0);
  EXPECT_EQ(task.op(move).conditional.size(), 4u);  // add and delete `at` for 2 portables
  EXPECT_EQ(task.negativeGoal().size(), 2u);
}

TEST(Grounder, DetectsUnreachableGoal) {
  const auto t =
      loadTaskFromText(testing::readHanoiDomain(),
                       "(define (problem x) (:domain hanoi) (:objects p d1)"
                       " (:init (smaller p d1) (on d1 p) (clear d1)) (:goal (on p d1)))");
  EXPECT_FALSE(t.task->goalReachable());
}

TEST(Grounder, MissingCostValueIsAnError) {
  const Domain d = parseDomainFile(testing::dataPath("roads-domain.pddl"));
  const Problem p = parseProblem(
      "(define (problem r) (:domain roads) (:objects a b - city) (:init (at a) (road a b))"
      " (:goal (at b)) (:metric minimize (total-cost)))",
      d, "r.pddl");
  try {
    ground(d, p);
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "r.pddl:1:1: the cost of action 'drive' needs the value of (road-length a b), "
                 "which ':init' does not define");
  }
}

}  // namespace
}  // namespace tamp::pddl

namespace tamp::pddl {
namespace {

TEST(Grounder, TimeLimitEndsGroundingWithNoTask) {
  const Domain d = parseDomain(testing::readHanoiDomain(), "hanoi.pddl");
  const Problem p = parseProblem(testing::hanoiProblem(40), d, "hanoi-40.pddl");
  const GroundingResult out = ground(d, p, ResourceLimits{1e-9, 0});  // the first check is past it
  EXPECT_EQ(out.status, GroundingStatus::kTimeout);
  EXPECT_FALSE(out.task.has_value());
  const Problem small = parseProblem(testing::hanoiProblem(3), d, "hanoi-3.pddl");
  const GroundingResult task = ground(d, small, ResourceLimits{60.0, 0});
  ASSERT_EQ(task.status, GroundingStatus::kGrounded);
  ASSERT_TRUE(task.task.has_value());
  EXPECT_EQ(task.task->numOperators(), 50);
}

TEST(Grounder, MemoryLimitEndsGroundingWithAStatus) {
  // Hanoi 40 grounds ~70k operators; a limit below the process's size ends grounding at the
  // first check with the memory-limit status (no bad_alloc, no task). A generous one does not.
  const Domain d = parseDomain(testing::readHanoiDomain(), "hanoi.pddl");
  const Problem p = parseProblem(testing::hanoiProblem(40), d, "hanoi-40.pddl");
  const GroundingResult out = ground(d, p, ResourceLimits{0, 1024});
  EXPECT_EQ(out.status, GroundingStatus::kMemoryLimit);
  EXPECT_FALSE(out.task.has_value());
  const Problem small = parseProblem(testing::hanoiProblem(3), d, "hanoi-3.pddl");
  const GroundingResult fits = ground(d, small, ResourceLimits{0, std::size_t{64} << 30});
  ASSERT_EQ(fits.status, GroundingStatus::kGrounded);
  EXPECT_EQ(fits.task->numOperators(), 50);
}

}  // namespace
}  // namespace tamp::pddl

namespace tamp::pddl {
namespace {

using testing::NamedTask;

/// The semi-naive fixpoint (what ground() does) against the naive one: the same atoms and
/// operators, in the same order (the searches break ties by operator id), after as many passes.
void expectSameAsNaive(const Domain& d, const Problem& p) {
  const GroundTask semi_naive = ground(d, p, FixpointEvaluation::kSemiNaive);
  const GroundTask naive = ground(d, p, FixpointEvaluation::kNaive);
  const std::vector<std::string> listing = testing::taskListing(semi_naive);
  const std::vector<std::string> reference = testing::taskListing(naive);
  EXPECT_EQ(std::set<std::string>(listing.begin(), listing.end()),
            std::set<std::string>(reference.begin(), reference.end()));
  EXPECT_EQ(listing, reference);
  EXPECT_EQ(semi_naive.stats().relaxed_iterations, naive.stats().relaxed_iterations);
  EXPECT_EQ(semi_naive.stats().static_atoms, naive.stats().static_atoms);
}

class SemiNaiveFixpoint : public ::testing::TestWithParam<NamedTask> {};

TEST_P(SemiNaiveFixpoint, SemiNaiveGroundsTheNaiveTask) {
  const auto t = testing::loadNamedTask(GetParam());
  expectSameAsNaive(t.domain, t.problem);
}

INSTANTIATE_TEST_SUITE_P(TestDomainsAndEncodings, SemiNaiveFixpoint,
                         ::testing::ValuesIn(std::vector<NamedTask>{
                             {"blocks4", "blocksworld-domain.pddl", "blocksworld-4-0.pddl"},
                             {"blocks4_reverse", "blocksworld-domain.pddl",
                              "blocksworld-4-reverse.pddl"},
                             {"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl"},
                             {"briefcase1", "briefcase-domain.pddl", "briefcase-1.pddl"},
                             {"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl"},
                             {"gripper2", "gripper-domain.pddl", "gripper-2.pddl"},
                             {"gripper4", "gripper-domain.pddl", "gripper-4.pddl"},
                             {"logistics1", "logistics-domain.pddl", "logistics-1.pddl"},
                             {"logistics2", "logistics-domain.pddl", "logistics-2.pddl"},
                             {"roads1", "roads-domain.pddl", "roads-1.pddl"},
                             {"hanoi3", "hanoi-domain.pddl", "hanoi-3"},
                             {"hanoi7", "hanoi-domain.pddl", "hanoi-7"},
                             {"clutter_conditional8", "writer:clutter:conditional", "8:2"},
                             {"clutter_conditional32", "writer:clutter:conditional", "32:1"},
                             {"clutter_counts8", "writer:clutter:counts", "8:2"},
                             {"clutter_counts32", "writer:clutter:counts", "32:1"},
                             {"clutter_counts64", "writer:clutter:counts", "64:3"},
                             {"clutter_chain8", "writer:clutter:chain", "8:2"},
                             {"clutter_chain32", "writer:clutter:chain", "32:1"},
                             {"hanoi_arms5", "writer:hanoi:arms", "5:1"},
                             {"hanoi_classic6", "writer:hanoi:classic", "6:1"},
                             {"kitchen1", "writer:kitchen:strips", "1:1"},
                             {"kitchen3", "writer:kitchen:strips", "3:1"},
                             {"multi_clutter8", "writer:multi_clutter:conditional", "8:2"},
                             {"multi_clutter16", "writer:multi_clutter:conditional", "16:1"}}),
                         [](const auto& info) { return info.param.name; });

// Three schemas listed against the order they chain in, so that each pass reaches one more
// link. Pass 1: `go` reaches (at a). Pass 2: `light`'s binding for a, known since pass 1, fires
// its conditional effect (lit b) now that (seen a) holds; `go` reaches (at b). Pass 3: `finish`
// reaches (done) with (seen b) (lit b), and `light` (lit c); `go` (at c). Pass 4 reaches
// nothing new. A semi-naive fixpoint that skipped known bindings' conditional effects would
// never reach (lit b) and so never (done).
constexpr const char* kThirdPassDomain = R"(
(define (domain passes)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects)
  (:types place)
  (:constants hub - place)
  (:predicates (link ?x ?y - place) (at ?x - place) (seen ?x - place) (lit ?x - place) (done))
  (:action finish :parameters (?x - place)
    :precondition (and (seen ?x) (lit ?x) (not (= ?x hub)) (not (done)))
    :effect (done))
  (:action light :parameters (?x - place)
    :precondition (at hub)
    :effect (forall (?y - place) (when (and (link ?x ?y) (seen ?x)) (lit ?y))))
  (:action go :parameters (?x ?y - place)
    :precondition (and (at ?x) (link ?x ?y) (not (at ?y)))
    :effect (and (at ?y) (seen ?y))))
)";
constexpr const char* kThirdPassProblem = R"(
(define (problem passes-1) (:domain passes)
  (:objects a b c - place)
  (:init (at hub) (link hub a) (link a b) (link b c))
  (:goal (done)))
)";

TEST(Grounder, ReachesAFactOnTheThirdPassAsTheNaiveFixpointDoes) {
  const auto t = testing::loadTaskFromText(kThirdPassDomain, kThirdPassProblem);
  const GroundTask& task = *t.task;
  EXPECT_EQ(task.stats().relaxed_iterations, 4);
  EXPECT_TRUE(task.goalReachable());
  EXPECT_GE(task.findAtom("(done)"), 0);
  EXPECT_GE(task.findAtom("(lit c)"), 0);
  EXPECT_EQ(task.findAtom("(lit a)"), -1);  // nothing links to a but the hub, never seen
  // (finish hub) fails the inequality; (finish a) lacks (lit a); b and c remain, in the order
  // their facts were reached.
  std::vector<std::string> finishes;
  for (const Operator& o : task.operators())
    if (task.schemaName(o.schema) == "finish") finishes.push_back(o.name);
  EXPECT_EQ(finishes, (std::vector<std::string>{"(finish b)", "(finish c)"}));
  expectSameAsNaive(t.domain, t.problem);
}

}  // namespace
}  // namespace tamp::pddl
