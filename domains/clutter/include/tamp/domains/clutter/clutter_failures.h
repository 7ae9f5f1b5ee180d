#pragma once
// The seeded failure model of the clutter worlds (the paper's "actuation or grasping errors"),
// shared by the symbolic and the geometric world so that both planners, in either world, meet
// the same failures.
//
// Whether the n-th execution of a primitive kind on a given object fails is a pure function of
// (seed, kind, object, n), not of the order in which a planner happens to act or of how many
// other draws were made before.

#include <cstdint>
#include <unordered_map>

#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {

struct FailureModel {
  double grasp = 0.0, push = 0.0, place = 0.0, handover = 0.0;
  double probability(PrimitiveKind kind) const;
  /// Off: the default in tests.
  static FailureModel none() { return {}; }
  /// The default of experiments: errors common enough to make retry graphs appear.
  static FailureModel experiments() { return {0.3, 0.3, 0.1, 0.1}; }
};

/// Counts executions per (kind, object) and draws each one's outcome.
class FailureDraws {
 public:
  FailureDraws(FailureModel model, std::uint64_t seed) : model_(model), seed_(seed) {}
  /// Whether the next execution of `kind` on `object` fails (counts it).
  bool nextFails(PrimitiveKind kind, ObjectId object);
  const FailureModel& model() const { return model_; }

 private:
  FailureModel model_;
  std::uint64_t seed_;
  std::unordered_map<std::uint64_t, std::uint32_t> tries_;  // (kind, object) -> executions
};

}  // namespace tamp::domains::clutter
