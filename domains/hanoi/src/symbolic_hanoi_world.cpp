#include "tamp/domains/hanoi/symbolic_hanoi_world.h"

#include <stdexcept>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::hanoi {

bool geometricallyFeasible(const HanoiGeometry& geometry, const HanoiState& state,
                           const Primitive& p) {
  if (p.kind == PrimitiveKind::kHandOver) return true;
  const std::array<int, kRods> heights{state.height(0), state.height(1), state.height(2)};
  if (p.kind == PrimitiveKind::kPick)
    return geometry.approachFree(p.arm, p.rod, state.height(p.rod) - 1, *state.top(p.rod), heights);
  return geometry.approachFree(p.arm, p.rod, state.height(p.rod), *state.held(p.arm), heights);
}

SymbolicHanoiWorld::SymbolicHanoiWorld(const HanoiGeometry& geometry, HanoiState start,
                                       HanoiExecutionFault fault,
                                       std::optional<HanoiFailureDraws> draws)
    : geometry_(geometry),
      state_(std::move(start)),
      fault_(std::move(fault)),
      draws_(std::move(draws)) {}

bool SymbolicHanoiWorld::execute(const Primitive& p) {
  if (!state_.possible(p))
    throw std::logic_error("hanoi world: " + toString(p) + " is not possible in " + state_.key());
  if (!geometricallyFeasible(geometry_, state_, p))
    throw std::logic_error("hanoi world: " + toString(p) + " has no motion in " + state_.key());
  ++executions_;
  // One draw per execution, whatever the test's fault says (hanoi_failures.h).
  last_failure_drawn_ = draws_ && draws_->nextFails(state_, p);
  if (last_failure_drawn_ || (fault_ && fault_(state_, p))) {
    ++failures_;
    return false;
  }
  state_.apply(p);
  return true;
}

int SymbolicHanoiMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                         const HanoiState& state) {
  const ScopedTimer timer(seconds_);
  obstruction_.reset();
  HanoiState scratch = state;  // later primitives see the effects of earlier ones
  std::optional<Grip> grip;    // decided by the plan's pick or hand-over
  for (const Primitive& p : plan) {
    ++attempts_;
    if (!scratch.possible(p)) return 0;
    if (!geometricallyFeasible(geometry_, scratch, p)) {
      obstruction_ = HanoiObstruction{p, scratch, grip};
      return 0;
    }
    scratch.apply(p);
    grip = gripAfter(grip, p);
  }
  return 1;
}

}  // namespace tamp::domains::hanoi
