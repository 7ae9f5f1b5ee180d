#pragma once
// ActionFailures: the paper's "actuation or grasping errors", seeded. Each action kind fails with
// its own probability; all are 0 by default (tests), experiments switch them on. The executor
// asks shouldFail() once per action and carries out the failure in the simulator (a grasp that
// does not close, an object dropped on the way), so the world stays consistent and perception
// reports what actually happened. (A domain that draws its own failures, keyed by object and
// execution, passes the skills its decision instead.)

#include <array>
#include <cstdint>
#include <random>
#include <string_view>

namespace tamp::geometry {

enum class ActionKind { Pick, Place, Push, Handover, Move };
inline constexpr int kActionKinds = 5;

class ActionFailures {
 public:
  explicit ActionFailures(std::uint64_t seed = 1) : rng_(seed) {}
  void setProbability(ActionKind kind, double p) { p_[static_cast<int>(kind)] = p; }
  double probability(ActionKind kind) const { return p_[static_cast<int>(kind)]; }
  /// One seeded draw: true when this execution of `kind` fails.
  bool shouldFail(ActionKind kind) {
    // Always one draw per call, so that switching one kind on does not shift the others' draws.
    const double u = static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0);
    return u < p_[static_cast<int>(kind)];
  }

 private:
  std::mt19937_64 rng_;
  std::array<double, kActionKinds> p_{};
};

}  // namespace tamp::geometry
