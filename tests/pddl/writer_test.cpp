#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <string>
#include <vector>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {
namespace {

SearchResult solve(const GroundTask& task, const std::string& search,
                   const std::string& heuristic) {
  SearchOptions options;
  options.algorithm = parseSearchAlgorithm(search);
  auto h = makeHeuristic(heuristic, task);
  return eagerSearch(task, h.get(), options);
}

TEST(Writers, EveryEncodingParsesGroundsAndIsSolved) {
  const std::vector<std::pair<std::string, int>> sizes = {
      {"clutter", 8}, {"hanoi", 3}, {"kitchen", 1}, {"multi_clutter", 8}};
  for (const auto& [domain, size] : sizes)
    for (const std::string& encoding : domains::pddl_writers::encodingNames(domain)) {
      const auto t = testing::loadWrittenTask(domain, encoding, size, 2);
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
    for (const std::string& encoding : domains::pddl_writers::encodingNames("clutter")) {
      const auto t = testing::loadWrittenTask("clutter", encoding, 8, seed);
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
  // 12 objects, two seeds with real clutter (optimal 13 and 9): UCS proves the optimum, A* with
  // LM-cut must match it in the conditional-effects and the chain encoding.
  for (unsigned seed : {4u, 6u}) {
    const SearchResult ucs =
        solve(*testing::loadWrittenTask("clutter", "conditional", 12, seed).task, "ucs", "blind");
    ASSERT_EQ(ucs.status, SearchStatus::kSolved);
    EXPECT_GE(ucs.cost, 9);
    for (const char* encoding : {"conditional", "chain"}) {
      const SearchResult a =
          solve(*testing::loadWrittenTask("clutter", encoding, 12, seed).task, "astar", "lmcut");
      EXPECT_EQ(a.cost, ucs.cost) << encoding << " seed " << seed;
    }
  }
}

// The clutter problem a writer writes for `scene` in `encoding`, loaded and grounded.
testing::LoadedTask clutterTask(const domains::pddl_writers::ClutterScene& scene,
                                const std::string& encoding) {
  return testing::loadTaskFromText(
      readTextFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                   domains::pddl_writers::domainFile("clutter", encoding)),
      domains::pddl_writers::writeClutterProblem(scene, encoding));
}

// Which objects can leave the table, by removing one at a time any object an arm reaches whose
// blockers have all left (removing never hurts, so this finds them all).
std::vector<bool> removableByHand(const domains::pddl_writers::ClutterScene& s) {
  std::vector<bool> gone(s.objects, false);
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < s.objects; ++o) {
      if (gone[o] || !(s.reach[0][o] || s.reach[1][o])) continue;
      bool free = true;
      for (const auto& [b, x] : s.blocks[0]) free = free && (x != o || gone[b]);
      if (free) gone[o] = changed = true;
    }
  }
  return gone;
}

TEST(Writers, ClutterReachNoPlanCanUseIsLeftOut) {
  // o1 (the target) waits for o2 and o3; no arm reaches o3. The counts encoding's relaxation
  // would release o1's count twice through o2; without o1's reach no grasp of it is grounded, and
  // the search ends at the first state.
  domains::pddl_writers::ClutterScene s;
  s.objects = 3;
  s.x = {0.5, 0.4, 0.6};
  s.y = {0.5, 0.3, 0.3};
  s.large = {false, false, false};
  s.reach = {{true, true, false}, {false, false, false}};
  s.blocks = {{{1, 0}, {2, 0}}};
  s.targets = {0};
  EXPECT_EQ(s.usableReach(),
            (std::vector<std::vector<bool>>{{false, true, false}, {false, false, false}}));
  const std::string counts = domains::pddl_writers::writeClutterProblem(s, "counts");
  EXPECT_NE(counts.find("(reach left o2)"), std::string::npos);
  EXPECT_EQ(counts.find("(reach left o1)"), std::string::npos);
  for (const std::string& encoding : domains::pddl_writers::encodingNames("clutter")) {
    const SearchResult r = solve(*clutterTask(s, encoding).task, "gbfs", "ff");
    EXPECT_EQ(r.status, SearchStatus::kUnsolvable) << encoding;
    EXPECT_LE(r.stats.expanded, 1) << encoding;
  }

  // Random small scenes (cycles and unreached blockers included): the reach kept is what the
  // removal by hand allows, and every encoding is solved exactly when the target can leave, at
  // one optimal cost.
  int solvable = 0, unsolvable = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution coin(0.75), pair(0.3);
    domains::pddl_writers::ClutterScene r;
    r.objects = 5;
    r.x.assign(5, 0.5);
    r.y.assign(5, 0.5);
    r.large = {false, false, true, false, true};
    r.reach.assign(2, std::vector<bool>(5));
    for (auto& arm : r.reach)
      for (int o = 0; o < 5; ++o) arm[o] = coin(rng);
    r.blocks.resize(1);
    for (int b = 0; b < 5; ++b)
      for (int o = 0; o < 5; ++o)
        if (b != o && pair(rng)) r.blocks[0].push_back({b, o});
    r.targets = {0};
    const std::vector<bool> gone = removableByHand(r);
    const auto usable = r.usableReach();
    for (int a = 0; a < 2; ++a)
      for (int o = 0; o < 5; ++o) {
        bool blockers_leave = true;
        for (const auto& [b, x] : r.blocks[0])
          blockers_leave = blockers_leave && (x != o || gone[b]);
        EXPECT_EQ(usable[a][o], r.reach[a][o] && blockers_leave) << "seed " << seed;
      }
    long long reference = -1;
    for (const std::string& encoding : domains::pddl_writers::encodingNames("clutter")) {
      const SearchResult result = solve(*clutterTask(r, encoding).task, "astar", "lmcut");
      ASSERT_EQ(result.status == SearchStatus::kSolved, gone[0]) << encoding << " seed " << seed;
      if (!gone[0]) continue;
      if (reference < 0) reference = result.cost;
      EXPECT_EQ(result.cost, reference) << encoding << " seed " << seed;
    }
    ++(gone[0] ? solvable : unsolvable);
  }
  EXPECT_GE(solvable, 5);
  EXPECT_GE(unsolvable, 5);

  // multi_clutter: each robot's reach is judged from its own viewpoint. No robot reaches o2,
  // which is in robot1's way to o1 only.
  domains::pddl_writers::ClutterScene m;
  m.objects = 2;
  m.x = m.y = {0.5, 0.5};
  m.large = {false, false};
  m.reach = {{true, false}, {true, false}};
  m.blocks = {{{1, 0}}, {}};
  m.targets = {0};
  EXPECT_EQ(m.usableReach(), (std::vector<std::vector<bool>>{{false, false}, {true, false}}));
}

TEST(Writers, ClassicHanoiHasTheKnownOptimalCost) {
  for (int n = 1; n <= 6; ++n) {
    const auto t = testing::loadWrittenTask("hanoi", "classic", n, 1);
    EXPECT_EQ(solve(*t.task, "astar", "blind").cost, (1LL << n) - 1) << n;
  }
}

/// Optimal cost of moving n discs from rod 0 to rod 2 in the classic puzzle when a move costs
/// move_cost[from][to]: Dijkstra over the 3^n configurations (rod of each disc, disc 0 smallest),
/// independent of the PDDL encoding.
long long weightedHanoiOptimum(int n, const int move_cost[3][3]) {
  const auto encode = [](const std::vector<int>& rods) {
    int s = 0;
    for (int i = static_cast<int>(rods.size()) - 1; i >= 0; --i) s = s * 3 + rods[i];
    return s;
  };
  int states = 1;
  for (int i = 0; i < n; ++i) states *= 3;
  std::vector<long long> dist(states, -1);
  using Entry = std::pair<long long, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({0, 0});
  const int goal = states - 1;  // every disc on rod 2
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (dist[s] >= 0) continue;
    dist[s] = d;
    if (s == goal) return d;
    std::vector<int> rods(n);
    for (int i = 0, x = s; i < n; ++i, x /= 3) rods[i] = x % 3;
    int top[3] = {n, n, n};  // smallest disc on each rod
    for (int i = n - 1; i >= 0; --i) top[rods[i]] = i;
    for (int from = 0; from < 3; ++from)
      for (int to = 0; to < 3; ++to)
        if (from != to && top[from] < top[to]) {
          std::vector<int> next = rods;
          next[top[from]] = to;
          open.push({d + move_cost[from][to], encode(next)});
        }
  }
  return -1;
}

/// Cost of the classic 2^n - 1 move solution (rod 0 to rod 2) under move_cost.
long long classicSolutionCost(int n, int from, int via, int to, const int move_cost[3][3]) {
  if (n == 0) return 0;
  return classicSolutionCost(n - 1, from, to, via, move_cost) + move_cost[from][to] +
         classicSolutionCost(n - 1, via, from, to, move_cost);
}

TEST(Writers, TwoArmHanoiOptimumIsTheClassicSolutionWithHandOvers) {
  // Left arm: rods 1-2, right arm: rods 2-3. pick + place = 2; rod 1 <-> 3 needs a hand-over
  // (cost 2, as in hanoi.graph.yaml): 4. With one disc off the rods at a time a plan is a
  // sequence of classic moves, so the optimum is the weighted puzzle's: the classic solution
  // (2^n - 1 moves, J(n) = (2^n - (-1)^n) / 3 of them between rods 1 and 3).
  const int move_cost[3][3] = {{0, 2, 4}, {2, 0, 2}, {4, 2, 0}};
  const long long expected[] = {4, 8, 20, 40, 84, 168};
  for (int n = 1; n <= 6; ++n) {
    const long long jacobsthal = ((1LL << n) - (n % 2 == 0 ? 1 : -1)) / 3;
    EXPECT_EQ(expected[n - 1], 2 * ((1LL << n) - 1) + 2 * jacobsthal) << n;
    EXPECT_EQ(weightedHanoiOptimum(n, move_cost), expected[n - 1]) << n;
    EXPECT_EQ(classicSolutionCost(n, 0, 1, 2, move_cost), expected[n - 1]) << n;
    const auto t = testing::loadWrittenTask("hanoi", "arms", n, 1);
    const SearchResult ucs = solve(*t.task, "ucs", "blind");
    ASSERT_EQ(ucs.status, SearchStatus::kSolved) << n;
    EXPECT_EQ(ucs.cost, expected[n - 1]) << n;
    EXPECT_EQ(solve(*t.task, "astar", "lmcut").cost, expected[n - 1]) << n;
    int handovers = 0;
    for (int op : ucs.plan) handovers += t.task->op(op).name.rfind("(hand-over", 0) == 0 ? 1 : 0;
    EXPECT_EQ(handovers, jacobsthal) << n;
  }
}

TEST(Writers, TwoArmHanoiHasAtMostOneDiscOffTheRods) {
  // Two held discs would make an arm a fourth peg (an easier puzzle than the paper's).
  const auto t = testing::loadWrittenTask("hanoi", "arms", 3, 1);
  const auto space = testing::enumerateStateSpace(*t.task);
  std::vector<int> holding;
  for (int a = 0; a < t.task->numAtoms(); ++a)
    if (t.task->atomName(a).rfind("(holding", 0) == 0) holding.push_back(a);
  ASSERT_EQ(holding.size(), 6u);  // 2 arms x 3 discs
  bool some_held = false;
  for (const auto& s : space.states) {
    int held = 0;
    for (int a : holding) held += testAtom(s.data(), a) ? 1 : 0;
    EXPECT_LE(held, 1);
    some_held = some_held || held == 1;
  }
  EXPECT_TRUE(some_held);
  EXPECT_EQ(space.h_star[0], 20);
}

TEST(Writers, KitchenPutsTheRadishBack) {
  const auto t = testing::loadWrittenTask("kitchen", "strips", 1, 1);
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
  EXPECT_EQ(domains::writePddlProblem({"clutter", "conditional", 32, 7}),
            domains::writePddlProblem({"clutter", "conditional", 32, 7}));
  EXPECT_NE(domains::writePddlProblem({"clutter", "conditional", 32, 7}),
            domains::writePddlProblem({"clutter", "conditional", 32, 8}));
  EXPECT_EQ(domains::writePddlProblem({"multi_clutter", "conditional", 32, 3}),
            domains::writePddlProblem({"multi_clutter", "conditional", 32, 3}));
}

TEST(Writers, UnknownNamesAreErrors) {
  EXPECT_THROW(domains::pddl_writers::domainFile("clutter", "magic"), PddlError);
  EXPECT_THROW(domains::pddl_writers::encodingNames("chess"), PddlError);
  EXPECT_THROW(domains::writePddlProblem({"hanoi", "arms", 0, 1}), PddlError);
}

}  // namespace
}  // namespace tamp::pddl
