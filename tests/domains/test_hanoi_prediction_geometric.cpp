// The symbolic world predicts the geometric one: for the configurations the classic solution
// visits (the runs' path when nothing fails), every pick and every place of each arm that the
// puzzle allows there is asked of both, the symbolic world's answer from the facts derived from
// the geometric scene (geometricallyFeasible on hanoi_geometry.h) and the geometric world's
// in-the-loop query (GeometricHanoiMotionPlanner: the grasp, the pre-grasp and the straight lift
// or descent over the rod's top, as the skills check them). Hand-overs are feasible in both.
// Where they disagree is counted, printed and bounded by what docs/hanoi.md documents. In the
// `blocking` scene every configuration of a few disks is asked, and the primitives a stack on
// another rod blocks are counted apart: the geometry, not a rule, decides them in both worlds.
#include <gtest/gtest.h>

#include <array>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"
#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_move_policy.h"

namespace tamp::domains::hanoi {
namespace {

struct Agreement {
  std::size_t both_feasible = 0, both_infeasible = 0;
  /// Infeasible in both although the derived grasp exists in the empty scene: a stack on
  /// another rod blocks it.
  std::size_t blocked_in_both = 0;
  std::size_t symbolic_only = 0;   ///< derived feasible, no motion found by the geometric query
  std::size_t geometric_only = 0;  ///< derived infeasible, the geometric query found a motion
  std::vector<std::string> disagreements;
  std::set<std::string> seen;  ///< configuration + primitive: each asked once
  std::size_t asked() const {
    return both_feasible + both_infeasible + symbolic_only + geometric_only;
  }
};

void compare(const HanoiGeometry& facts, GeometricHanoiMotionPlanner& planner,
             const HanoiState& state, const Primitive& p, Agreement& a) {
  if (!a.seen.insert(state.key() + '|' + toString(p)).second) return;
  const bool symbolic = geometricallyFeasible(facts, state, p);
  const bool geometric = planner.simulate({p}, state) > 0;
  if (symbolic && geometric) ++a.both_feasible;
  if (!symbolic && !geometric) {
    ++a.both_infeasible;
    const int level =
        p.kind == PrimitiveKind::kPick ? state.height(p.rod) - 1 : state.height(p.rod);
    const int size = p.kind == PrimitiveKind::kPick ? *state.top(p.rod) : *state.held(p.arm);
    if (facts.graspable(p.arm, p.rod, level, size)) ++a.blocked_in_both;
  }
  if (symbolic == geometric) return;
  ++(symbolic ? a.symbolic_only : a.geometric_only);
  a.disagreements.push_back(std::string(symbolic ? "derived only: " : "geometric only: ") +
                            toString(p) + " in " + state.key());
}

// Every pick and place allowed in the configurations `states` (hands free) and in the held
// states after each pick, in the scene named `scene`.
Agreement compareIn(const std::string& scene, const std::vector<HanoiState>& states) {
  const int n = states.front().disks();
  const HanoiGeometry& facts = derivedHanoiGeometry(scene, n);
  GeometricHanoiWorld world(*HanoiScene::named(scene), HanoiState(n, 0), 1);
  GeometricHanoiMotionPlanner planner(world);
  Agreement a;
  for (const HanoiState& s : states)
    for (int rod = 0; rod < kRods; ++rod)
      for (const Arm arm : {Arm::kLeft, Arm::kRight}) {
        const Primitive pick{PrimitiveKind::kPick, arm, rod};
        if (!s.possible(pick)) continue;
        compare(facts, planner, s, pick, a);
        HanoiState held = s;
        held.apply(pick);
        for (int onto = 0; onto < kRods; ++onto) {
          const Primitive place{PrimitiveKind::kPlace, arm, onto};
          if (held.possible(place)) compare(facts, planner, held, place, a);
        }
      }
  std::cout << scene << ", " << n << " disks: " << a.asked() << " primitives asked, "
            << a.both_feasible << " feasible in both, " << a.both_infeasible
            << " infeasible in both (" << a.blocked_in_both << " blocked by a stack), "
            << a.symbolic_only << " derived only, " << a.geometric_only << " geometric only\n";
  for (const std::string& d : a.disagreements) std::cout << "  " << d << "\n";
  return a;
}

// The configurations the classic solution of `n` disks visits.
std::vector<HanoiState> classicSolution(int n) {
  std::vector<HanoiState> states{HanoiState(n, 0)};
  while (const auto move = oracleMove(states.back(), 2)) {
    HanoiState s = states.back();
    s.apply({PrimitiveKind::kPick, Arm::kLeft, move->from});  // the puzzle alone: any arm
    s.apply({PrimitiveKind::kPlace, Arm::kLeft, move->to});
    states.push_back(s);
  }
  return states;
}

// Every configuration of `n` disks (3^n: each disk on one rod, each rod's disks largest first).
std::vector<HanoiState> everyConfiguration(int n) {
  std::vector<HanoiState> states;
  int count = 1;
  for (int i = 0; i < n; ++i) count *= kRods;
  for (int code = 0; code < count; ++code) {
    std::array<std::vector<int>, kRods> rods;
    int c = code;
    for (int disk = n - 1; disk >= 0; --disk, c /= kRods)
      rods[static_cast<std::size_t>(c % kRods)].push_back(disk);
    states.emplace_back(n, rods, std::nullopt, std::nullopt);
  }
  return states;
}

Agreement compareAlongTheClassicSolution(int n) {
  return compareIn("standard", classicSolution(n));
}

// Measured (docs/hanoi.md, "Derived facts"): the derived facts never miss a motion the
// geometric query finds; where they disagree, the derived grasp exists but no IK branch of it
// rises (or lifts) straight over the rod's top, which the derivation does not check: one place
// at 3 disks, one at 4.
TEST(HanoiPrediction, TheDerivedFactsPredictTheGeometricQueriesAtThreeDisks) {
  const Agreement a = compareAlongTheClassicSolution(3);
  EXPECT_GT(a.both_feasible, 0u);
  EXPECT_GT(a.both_infeasible, 0u);  // the far rod of each arm
  EXPECT_EQ(a.geometric_only, 0u);
  EXPECT_LE(a.symbolic_only, 1u);
  EXPECT_GE(a.both_feasible + a.both_infeasible, 71u);
}

TEST(HanoiPrediction, TheDerivedFactsPredictTheGeometricQueriesAtFourDisks) {
  const Agreement a = compareAlongTheClassicSolution(4);
  EXPECT_GT(a.both_infeasible, 0u);
  EXPECT_EQ(a.geometric_only, 0u);
  EXPECT_LE(a.symbolic_only, 1u);
  EXPECT_GE(a.both_feasible + a.both_infeasible, 159u);
}

// The blocking scene: in every configuration of 3 disks, a stack on rod 1 (3) a level or two
// taller than the grasp on rod 2 blocks the left (right) arm's pick or place there, in the
// geometric query as in the derived facts.
// Measured (docs/hanoi.md): 228 asked, 12 blocked in both, none the geometric query finds and the
// derived facts miss; the derived facts give a motion to 21 places (an arm onto the far rod, or
// onto rod 2) whose straight rise over the rod's top the geometric query does not find, which
// the derivation does not check.
TEST(HanoiPrediction, TheBlockingSceneBlocksInBothWorldsAtThreeDisks) {
  const Agreement a = compareIn("blocking", everyConfiguration(3));
  EXPECT_GE(a.blocked_in_both, 12u);
  EXPECT_EQ(a.geometric_only, 0u);
  EXPECT_LE(a.symbolic_only, 21u);
  for (const std::string& d : a.disagreements)
    EXPECT_EQ(d.rfind("derived only: place", 0), 0u) << d;
  EXPECT_GE(a.both_feasible + a.both_infeasible, 207u);
}

}  // namespace
}  // namespace tamp::domains::hanoi
