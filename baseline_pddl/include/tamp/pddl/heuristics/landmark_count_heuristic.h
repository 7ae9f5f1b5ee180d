#pragma once
// The landmark-count heuristic of LAMA (Richter, Helmert & Westphal, AAAI 2008; Richter &
// Westphal, JAIR 2010), in the form of Fast Downward's `landmark_sum`: landmarks and orders from
// landmark_graph.h, computed once from the initial state. Each registered state carries two sets
// of landmarks in a side array indexed by its state id (as Fast Downward's per-state bitsets):
// - past: true at some point on the path to the state. Along a transition, past(child) =
//   past(parent) ∪ {landmarks true in child}; a state reached on several paths keeps the
//   intersection (only what every path achieved).
// - future: still to be achieved: not past, or past but needed again: a goal that is false now,
//   a landmark false now that is greedy-necessary before a landmark not yet past, or the goal end
//   q of a reasonable order p ->r q whose p is not past yet.
// h = the sum over the future landmarks of the cheapest achiever's cost (under the cost type;
// with unit cost it counts them). Inadmissible. Preferred operators (optional, off in LAMA-first
// as in Fast Downward): the applicable operators with an effect that fires and achieves a future
// landmark that is false now.
#include <cstdint>
#include <memory>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/heuristics/landmark_graph.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {

class LandmarkCountHeuristic final : public Heuristic {
 public:
  LandmarkCountHeuristic(const GroundTask& task, CostType cost_type = CostType::kNormal,
                         bool preferred_operators = false);
  /// Without a path: the state is treated as the start of one (past = what is true in it).
  Cost evaluate(const PackedWord* state) override;
  std::string name() const override;
  bool providesPreferredOperators() const override { return preferred_operators_; }
  bool isPathDependent() const override { return true; }
  void notifyInitialState(int id, const PackedWord* state) override;
  void notifyTransition(int parent_id, int op, int child_id, const PackedWord* child) override;
  Cost evaluateState(int id, const PackedWord* state) override;

  const LandmarkGraph& graph() const { return graph_; }
  /// Bytes of per-state landmark data so far.
  std::size_t memoryBytes() const { return status_.capacity() * sizeof(std::uint64_t); }

 private:
  using Word = std::uint64_t;
  Word* past(int id) { return &status_[static_cast<std::size_t>(id) * 2 * words_]; }
  Word* future(int id) { return past(id) + words_; }
  void ensure(int id);
  /// Sets the future bits that the orders and the goal add in `state` (past/future filled).
  void progressOrders(const PackedWord* state, const Word* past, Word* future) const;
  /// Past and future landmarks of `state` seen alone (true now: past), with the orders applied.
  void statusOfState(const PackedWord* state, Word* past, Word* future) const;
  Cost value(const PackedWord* state, const Word* future);

  const GroundTask& task_;
  CostType cost_type_;
  bool preferred_operators_;
  LandmarkGraph graph_;
  SuccessorGenerator successors_;
  std::vector<Cost> min_cost_;  ///< per landmark: the cheapest achiever under cost_type_
  int words_;
  std::vector<Word> status_;  ///< per state id: past, then future (words_ each)
  std::vector<char> initialized_;
  std::vector<Word> scratch_past_, scratch_future_;
  std::vector<int> applicable_;
};

}  // namespace tamp::pddl
