#pragma once
// The Motion Planner of the `symbolic` clutter world: feasibility comes from the blocking
// relation instead of OMPL. simulate() is the in-the-loop simulation of Workflow 1: it checks
// that the primitives of a transition apply in order from the current state and answers how
// many candidate motions exist (0: no motion; else `candidates`, one execution budget each).
// Each primitive of the transition is one motion query: `candidates` attempts when it applies,
// one attempt when it does not (the query that found nothing), so a transition of two
// primitives costs what two single-primitive transitions cost.

#include <vector>

#include "tamp/domains/clutter/clutter_world.h"

namespace tamp::domains::clutter {

class SymbolicMotionPlanner final : public ClutterMotionPlanner {
 public:
  explicit SymbolicMotionPlanner(int candidates = 3) : candidates_(candidates) {}

  /// Candidate motions for executing `plan` from `state` (0 when some primitive cannot apply).
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override;

  std::size_t attempts() const override { return attempts_; }
  double seconds() const override { return seconds_; }
  int candidates() const { return candidates_; }

 private:
  int candidates_;
  std::size_t attempts_ = 0;
  double seconds_ = 0.0;
};

}  // namespace tamp::domains::clutter
