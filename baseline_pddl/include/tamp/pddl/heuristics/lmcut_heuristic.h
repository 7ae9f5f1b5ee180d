#pragma once
// LM-cut (Helmert & Domshlak 2009): repeatedly compute h_max, find a cut of the justification
// graph between the state and the goal (operators whose h_max supporter is reachable from the
// state without entering the zero-cost goal plateau and that achieve an atom of the plateau), add
// the cheapest cost in the cut to h and subtract it from every operator in the cut.
//
// Conditional effects (not handled by Fast Downward's LM-cut) are treated as in the basic
// extension of Röger, Pommerening & Helmert (ECAI 2014): each effect becomes its own relaxed
// operator with precondition pre(o) + condition, but all relaxed operators of one ground operator
// share one cost, and a cut reduces that cost once. Every relaxed plan contains an operator of
// each cut, so the cost partitioning stays admissible. Negative conditions are ignored (relaxed).
// The sum of the cuts can then fall below h_max (an effect may use up its operator's shared
// cost), so evaluate() returns max(h_max, sum of cuts); in STRIPS tasks that is the sum.
//
// evaluate() runs the interruption check (heuristic.h) every few cuts, so one evaluation on a
// large task can be ended by the search's time limit.
#include <memory>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

namespace detail {
class BucketQueue;
}

class LmCutHeuristic final : public Heuristic {
 public:
  explicit LmCutHeuristic(const GroundTask& task, CostType cost_type = CostType::kNormal);
  ~LmCutHeuristic() override;
  Cost evaluate(const PackedWord* state) override;
  std::string name() const override {
    return cost_type_ == CostType::kNormal ? "lmcut" : "lmcut(" + toString(cost_type_) + ")";
  }
  bool isAdmissible() const override { return cost_type_ == CostType::kNormal; }
  /// After evaluate(): the number of landmarks (cuts) found.
  int numLandmarks() const { return landmarks_; }

 private:
  struct RelaxedOperator {
    std::vector<int> precondition;  ///< includes the artificial init atom if otherwise empty
    std::vector<int> effects;
    int op;  ///< ground operator whose cost it shares; -1 for the artificial goal operator
  };

  /// The same as relaxed_cost_ of the operator; the incremental h_max reads it this way
  /// (measured: its loop compiles to fewer instructions than with relaxed_cost_).
  Cost cost(const RelaxedOperator& r) const { return r.op < 0 ? 0 : cost_[r.op]; }
  void computeHmax(const PackedWord* state);
  /// After the costs of the operators in `cut` dropped: lowers h_max values from their relaxed
  /// operators on (costs only fall, so a Dijkstra from there suffices, as in Fast Downward).
  void updateHmax(const std::vector<int>& cut);
  void propagate();

  const GroundTask& task_;
  CostType cost_type_;
  std::vector<Cost> base_cost_;  ///< per ground operator, under cost_type_
  int init_atom_;
  int goal_atom_;
  std::vector<RelaxedOperator> relaxed_;
  std::vector<std::vector<int>> precondition_of_;
  std::vector<std::vector<int>> achievers_;
  std::vector<std::vector<int>> relaxed_of_op_;
  std::unique_ptr<detail::BucketQueue> queue_;  ///< reused across calls
  // Scratch, per evaluation.
  std::vector<Cost> cost_;  ///< per ground operator
  /// Per relaxed operator: the cost of its ground operator (0 for the goal operator), kept
  /// in step with cost_ so that the explorations read it without an indirection.
  std::vector<Cost> relaxed_cost_, initial_relaxed_cost_;
  std::vector<Cost> hmax_;
  std::vector<int> supporter_;        ///< per relaxed operator: its precondition of maximal h_max
  std::vector<Cost> supporter_cost_;  ///< per relaxed operator: h_max of its supporter
  // The relaxed operators each atom supports, as intrusive doubly linked lists, so that the cut
  // search follows supporter edges without scanning every operator an atom is a precondition of.
  std::vector<int> supported_head_;  ///< per atom: first operator it supports, -1 if none
  std::vector<int> supported_next_, supported_prev_;  ///< per relaxed operator
  void link(int r, int atom) {
    supported_prev_[r] = -1;
    supported_next_[r] = supported_head_[atom];
    if (supported_head_[atom] >= 0) supported_prev_[supported_head_[atom]] = r;
    supported_head_[atom] = r;
  }
  void unlink(int r, int atom) {
    if (supported_prev_[r] >= 0)
      supported_next_[supported_prev_[r]] = supported_next_[r];
    else
      supported_head_[atom] = supported_next_[r];
    if (supported_next_[r] >= 0) supported_prev_[supported_next_[r]] = supported_prev_[r];
  }
  std::vector<int> precondition_count_;  ///< per relaxed operator: the reset of unsatisfied_
  std::vector<int> unsatisfied_;
  /// Per atom, per cut: where the cut search has put it.
  enum Zone : int { kUnreached = 0, kBeforeGoalZone = 1, kGoalZone = 2 };
  // int rather than char: a store through char may alias any array, which makes the compiler
  // reload the other arrays' data pointers in the cut search's loops.
  std::vector<int> zone_;
  std::vector<int> in_cut_;
  int landmarks_ = 0;
};

}  // namespace tamp::pddl
