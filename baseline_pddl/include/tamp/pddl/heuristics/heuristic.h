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
//
// Long evaluations (LM-cut on a large task) call an interruption check now and then; the search
// sets it to its time-limit check, which throws to end the search, so that no evaluation runs
// far past the limit and none returns a partial value.
#include <functional>
#include <string>
#include <utility>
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

  /// Called during long evaluations; it ends one by throwing (the heuristic stays usable for the
  /// next evaluation). Empty, the default: evaluations are never interrupted.
  void setInterruptionCheck(std::function<void()> check) { interruption_check_ = std::move(check); }

 protected:
  /// For evaluate(): runs the interruption check, which may throw.
  void checkInterruption() const {
    if (interruption_check_) interruption_check_();
  }

  std::vector<int> preferred_;

 private:
  std::function<void()> interruption_check_;
};

}  // namespace tamp::pddl
