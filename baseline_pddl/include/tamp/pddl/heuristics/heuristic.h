#pragma once
// The heuristic interface: an estimate of the cost to reach the goal from a packed state of the
// ground task. Heuristics are stateful (scratch buffers) and not thread safe: one per search.
#include <limits>
#include <string>

#include "tamp/pddl/packed_state.h"

namespace tamp::pddl {

class Heuristic {
 public:
  /// The estimate for states from which the goal is provably unreachable.
  static constexpr int kDeadEnd = std::numeric_limits<int>::max();

  virtual ~Heuristic() = default;
  virtual int evaluate(const PackedWord* state) = 0;
  virtual std::string name() const = 0;
  /// True if the estimate never exceeds the optimal cost (so A* returns optimal plans).
  virtual bool isAdmissible() const { return false; }
};

}  // namespace tamp::pddl
