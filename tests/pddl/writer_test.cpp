#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"
#include "tamp/pddl/writers/problem_writer.h"

namespace tamp::pddl {
namespace {

testing::LoadedTask generated(const std::string& domain, const std::string& encoding, int size, unsigned seed) {
  const std::string file = std::string(TAMP_DOMAINS_DIR) + "/" + writers::domainFile(domain, encoding);
  return testing::loadTaskFromText(readTextFile(file), writers::writeProblem(domain, encoding, size, seed));
}

SearchResult solve(const GroundTask& task, const std::string& search, const std::string& heuristic) {
  SearchOptions options;
  options.algorithm = parseSearchAlgorithm(search);
  auto h = makeHeuristic(heuristic, task);
  return eagerSearch(task, h.get(), options);
}

TEST(Writers, EveryEncodingParsesGroundsAndIsSolved) {
  const std::vector<std::pair<std::string, int>> sizes = {{"clutter", 8}, {"hanoi", 3}, {"kitchen", 1}, {"multi_clutter", 8}};
  for (const auto& [domain, size] : sizes)
    for (const std::string& encoding : writers::encodingNames(domain)) {
      const auto t = generated(domain, encoding, size, 2);
      const SearchResult r = solve(*t.task, "gbfs", "ff");
      ASSERT_EQ(r.status, SearchStatus::kSolved) << domain << " " << encoding;
      const PlanValidation v = validatePlan(*t.task, r.plan);
      EXPECT_TRUE(v.valid) << domain << " " << encoding << ": " << v.error;
    }
}

TEST(Writers, ClutterEncodingsAgreeOnTheOptimalCost) {
  // Three encodings of the same scene must have the same optimal cost (bookkeeping costs 0).
  int nontrivial = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    long long reference = -1;
    for (const std::string& encoding : writers::encodingNames("clutter")) {
      const auto t = generated("clutter", encoding, 8, seed);
      const SearchResult r = solve(*t.task, "astar", "lmcut");
      ASSERT_EQ(r.status, SearchStatus::kSolved) << encoding << " seed " << seed;
      if (reference < 0) reference = r.cost;
      EXPECT_EQ(r.cost, reference) << encoding << " seed " << seed;
    }
    nontrivial += reference > 2 ? 1 : 0;
  }
  EXPECT_GE(nontrivial, 2) << "the scenes should include some with real clutter";
}

TEST(Writers, LargerClutterScenesAgreeBetweenUcsAndLmCut) {
  // 12 objects, two seeds with real clutter (optimal 11 and 12): UCS proves the optimum, A* with
  // LM-cut must match it in the conditional-effects and the chain encoding.
  for (unsigned seed : {2u, 8u}) {
    const SearchResult ucs = solve(*generated("clutter", "conditional", 12, seed).task, "ucs", "blind");
    ASSERT_EQ(ucs.status, SearchStatus::kSolved);
    EXPECT_GE(ucs.cost, 11);
    for (const char* encoding : {"conditional", "chain"}) {
      const SearchResult a = solve(*generated("clutter", encoding, 12, seed).task, "astar", "lmcut");
      EXPECT_EQ(a.cost, ucs.cost) << encoding << " seed " << seed;
    }
  }
}

TEST(Writers, ClassicHanoiHasTheKnownOptimalCost) {
  for (int n = 1; n <= 6; ++n) {
    const auto t = generated("hanoi", "classic", n, 1);
    EXPECT_EQ(solve(*t.task, "astar", "blind").cost, (1LL << n) - 1) << n;
  }
}

TEST(Writers, TwoArmHanoiUsesHandOversAndIsOptimal) {
  const auto t = generated("hanoi", "arms", 3, 1);
  const SearchResult ucs = solve(*t.task, "ucs", "blind");
  const SearchResult lmcut = solve(*t.task, "astar", "lmcut");
  ASSERT_EQ(ucs.status, SearchStatus::kSolved);
  EXPECT_EQ(lmcut.cost, ucs.cost);
  const auto space = testing::enumerateStateSpace(*t.task);
  EXPECT_EQ(space.h_star[0], ucs.cost);
  int handovers = 0;
  for (int op : ucs.plan) handovers += t.task->op(op).name.rfind("(hand-over", 0) == 0 ? 1 : 0;
  EXPECT_GE(handovers, 1) << "rod 1 -> rod 3 needs both arms";
}

TEST(Writers, KitchenPutsTheRadishBack) {
  const auto t = generated("kitchen", "strips", 1, 1);
  const SearchResult r = solve(*t.task, "astar", "ff");
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  bool aside = false, back = false;
  for (int op : r.plan) {
    aside = aside || t.task->op(op).name.rfind("(move-radish-aside", 0) == 0;
    back = back || t.task->op(op).name.rfind("(put-radish-back", 0) == 0;
  }
  EXPECT_TRUE(aside && back) << "the radish is moved twice (non-monotonic)";
}

TEST(Writers, AreDeterministicInTheSeed) {
  EXPECT_EQ(writers::writeProblem("clutter", "conditional", 32, 7), writers::writeProblem("clutter", "conditional", 32, 7));
  EXPECT_NE(writers::writeProblem("clutter", "conditional", 32, 7), writers::writeProblem("clutter", "conditional", 32, 8));
  EXPECT_EQ(writers::writeProblem("multi_clutter", "conditional", 32, 3), writers::writeProblem("multi_clutter", "conditional", 32, 3));
}

TEST(Writers, UnknownNamesAreErrors) {
  EXPECT_THROW(writers::domainFile("clutter", "magic"), PddlError);
  EXPECT_THROW(writers::encodingNames("chess"), PddlError);
  EXPECT_THROW(writers::writeProblem("hanoi", "arms", 0, 1), PddlError);
}

}  // namespace
}  // namespace tamp::pddl
