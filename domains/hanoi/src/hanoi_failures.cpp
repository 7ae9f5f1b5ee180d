#include "tamp/domains/hanoi/hanoi_failures.h"

namespace tamp::domains::hanoi {

bool HanoiFailureDraws::nextFails(const HanoiState& state, const Primitive& p) {
  clutter::PrimitiveKind kind = clutter::PrimitiveKind::kHandOver;
  int disk = 0;
  switch (p.kind) {
    case PrimitiveKind::kPick:
      kind = clutter::PrimitiveKind::kGrasp;
      disk = *state.top(p.rod);
      break;
    case PrimitiveKind::kPlace:
      kind = clutter::PrimitiveKind::kPlaceInStorage;
      disk = *state.held(p.arm);
      break;
    case PrimitiveKind::kHandOver:
      disk = *state.held(p.arm);
      break;
  }
  return draws_.nextFails(kind, static_cast<clutter::ObjectId>(disk));
}

}  // namespace tamp::domains::hanoi
