#pragma once
// The seeded failure model of the other domains (clutter_failures.h: the paper's "actuation or
// grasping errors") for the Hanoi primitives: a pick draws as a grasp, a place as a place, a
// hand-over as a hand-over, each per disk. Whether the n-th execution of a kind on a disk fails is
// a pure function of (seed, kind, disk, n), so both planners, in either world, meet the same
// failures. A failed pick closes on nothing, a failed place keeps the disk in the hand, a failed
// hand-over leaves it with the giver: the configuration does not change.

#include <cstdint>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/hanoi/hanoi_state.h"

namespace tamp::domains::hanoi {

class HanoiFailureDraws {
 public:
  HanoiFailureDraws(clutter::FailureModel model, std::uint64_t seed) : draws_(model, seed) {}
  /// Whether the next execution of `p` (possible in `state`) fails; counts it.
  bool nextFails(const HanoiState& state, const Primitive& p);

 private:
  clutter::FailureDraws draws_;
};

}  // namespace tamp::domains::hanoi
