#pragma once
// The heuristic interface: an estimate of the cost to reach the goal from a packed state of the
// ground task. Heuristics are stateful (scratch buffers) and not thread safe: one per search.
//
// Two optional parts, as in Fast Downward's `Evaluator`:
// - preferred operators (FF's helpful actions): after evaluate(), the operators applicable in the
//   state that the estimate suggests; searches that use them ask providesPreferredOperators().
// - path dependence (the landmark-count heuristic): the value of a state depends on the path that
//   reached it. The search then names states by their registry id and reports every transition
//   before it evaluates the child (notifyInitialState / notifyTransition, then evaluateState).
#include <string>
#include <vector>

#include "tamp/pddl/cost.h"
#include "tamp/pddl/packed_state.h"

namespace tamp::pddl {

class Heuristic {
 public:
  /// The estimate for states from which the goal is provably unreachable; above every real cost.
  static constexpr Cost kDeadEnd = kInfiniteCost;

  virtual ~Heuristic() = default;
  virtual Cost evaluate(const PackedWord* state) = 0;
  virtual std::string name() const = 0;
  /// True if the estimate never exceeds the optimal cost (so A* returns optimal plans).
  virtual bool isAdmissible() const { return false; }

  /// True if preferredOperators() is filled by evaluate() / evaluateState().
  virtual bool providesPreferredOperators() const { return false; }
  /// After an evaluation: the preferred operators of that state (applicable, no duplicates).
  const std::vector<int>& preferredOperators() const { return preferred_; }

  virtual bool isPathDependent() const { return false; }
  /// Path-dependent heuristics: the search registered the initial state as `id`.
  virtual void notifyInitialState(int /*id*/, const PackedWord* /*state*/) {}
  /// Path-dependent heuristics: state `child_id` was reached from `parent_id` by `op`.
  virtual void notifyTransition(int /*parent_id*/, int /*op*/, int /*child_id*/,
                                const PackedWord* /*child*/) {}
  /// The estimate of registered state `id`; equal to evaluate() unless path dependent.
  virtual Cost evaluateState(int /*id*/, const PackedWord* state) { return evaluate(state); }

 protected:
  std::vector<int> preferred_;
};

}  // namespace tamp::pddl
