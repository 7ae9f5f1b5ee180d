// The symbolic world predicts the geometric one: for the configurations the classic solution
// visits (the runs' path when nothing fails), every pick and every place of each arm that the
// puzzle allows there is asked of both, the symbolic world's answer from the facts derived from
// the geometric scene (geometricallyFeasible on hanoi_geometry.h) and the geometric world's
// in-the-loop query (GeometricHanoiMotionPlanner: the grasp, the pre-grasp and the straight lift
// or descent over the rod's top, as the skills check them). Hand-overs are feasible in both.
// Where they disagree is counted, printed and bounded by what docs/hanoi.md documents.
#include <gtest/gtest.h>

#include <iostream>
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
  if (!symbolic && !geometric) ++a.both_infeasible;
  if (symbolic == geometric) return;
  ++(symbolic ? a.symbolic_only : a.geometric_only);
  a.disagreements.push_back(std::string(symbolic ? "derived only: " : "geometric only: ") +
                            toString(p) + " in " + state.key());
}

// Every pick and place allowed in the configurations of the classic solution of `n` disks and
// in the held states between them.
Agreement compareAlongTheClassicSolution(int n) {
  const HanoiGeometry& facts = derivedHanoiGeometry("standard", n);
  GeometricHanoiWorld world(HanoiScene::standard(), HanoiState(n, 0), 1);
  GeometricHanoiMotionPlanner planner(world);
  Agreement a;
  HanoiState s(n, 0);
  while (true) {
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
    const auto move = oracleMove(s, 2);
    if (!move) break;
    s.apply({PrimitiveKind::kPick, Arm::kLeft, move->from});  // the puzzle alone: any arm
    s.apply({PrimitiveKind::kPlace, Arm::kLeft, move->to});
  }
  std::cout << n << " disks: " << a.asked() << " primitives asked, " << a.both_feasible
            << " feasible in both, " << a.both_infeasible << " infeasible in both, "
            << a.symbolic_only << " derived only, " << a.geometric_only << " geometric only\n";
  for (const std::string& d : a.disagreements) std::cout << "  " << d << "\n";
  return a;
}

// Measured (docs/hanoi.md, "Derived facts"): the derived facts never miss a motion the
// geometric query finds; where they disagree, the derived grasp exists but no IK branch of it
// rises (or lifts) straight over the rod's top, which the derivation does not check: one place
// at 3 disks, two at 4.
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
  EXPECT_LE(a.symbolic_only, 2u);
  EXPECT_GE(a.both_feasible + a.both_infeasible, 158u);
}

}  // namespace
}  // namespace tamp::domains::hanoi
