#pragma once
// The one wall-clock stopwatch of the testbed: every module times its phases (task planning,
// motion planning, grounding, search) with it, so all figures in the run records are measured
// the same way, on the monotonic clock. In tamp::common, so that modules which must not depend on
// each other (idan, baseline_pddl, geometry) share it.
#include <chrono>

namespace tamp {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts running at construction.
  Stopwatch() : start_(Clock::now()) {}

  /// Seconds since construction or the last restart().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// Starts again from zero.
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

/// Adds the lifetime of the scope to a running total, also when the scope is left by an
/// exception: `{ ScopedTimer t(total_seconds_); ... }`.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total) {}
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  ~ScopedTimer() { total_ += watch_.seconds(); }

 private:
  double& total_;
  Stopwatch watch_;
};

/// Runs `work`, adds the time it took to `total` (also when it throws) and returns its result.
template <typename Work>
auto timed(double& total, Work&& work) {
  const ScopedTimer timer(total);
  return work();
}

}  // namespace tamp
