#pragma once
// Delete-relaxation heuristics h_max, h_add (Bonet & Geffner 2001) and h_FF (Hoffmann & Nebel
// 2001), computed as in Fast Downward: each operator becomes unary relaxed operators (one for its
// unconditional adds, one per conditional add effect, whose precondition includes the effect
// condition); deletes and negative conditions are ignored, which only makes h_max smaller, so it
// stays admissible. A Dijkstra-style exploration from the state's atoms yields the atom costs.
//
// h_FF's preferred operators (FF's helpful actions, as Fast Downward's `ff` reports them): the
// operators of the relaxed plan whose relaxed operator is applicable in the state, i.e. the
// operator is applicable (negative preconditions included) and, for a conditional effect, its
// condition holds too.
#include <memory>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

namespace detail {
class BucketQueue;
}

enum class RelaxationKind { kMax, kAdd, kFF };

class RelaxationHeuristic final : public Heuristic {
 public:
  RelaxationHeuristic(const GroundTask& task, RelaxationKind kind,
                      CostType cost_type = CostType::kNormal);
  ~RelaxationHeuristic() override;
  Cost evaluate(const PackedWord* state) override;
  std::string name() const override;
  bool isAdmissible() const override {
    return kind_ == RelaxationKind::kMax && cost_type_ == CostType::kNormal;
  }
  bool providesPreferredOperators() const override { return kind_ == RelaxationKind::kFF; }
  /// After evaluate(): the operators of the relaxed plan (h_FF only), in no particular order.
  const std::vector<int>& relaxedPlan() const { return relaxed_plan_; }

 private:
  /// Unary operators in flat arrays (the exploration touches them for every popped atom, so
  /// they are kept small and contiguous): preconditions and effects are ranges of pools.
  struct UnaryOperator {
    int pre_begin, pre_end;  ///< in pre_pool_
    int eff_begin, eff_end;  ///< in eff_pool_
    Cost cost;
    int op;  ///< the ground operator it came from
  };
  /// What an evaluation changes per unary operator, reset from `initial_counters_`.
  struct Counter {
    Cost cost;  ///< h_add: cost + sum of the preconditions' costs so far
    int unsatisfied;
  };

  /// Runs the exploration; returns false if some goal atom is unreachable.
  bool explore(const PackedWord* state);
  /// Unary operator `u` reached its last precondition: its effects may get cheaper.
  void fire(int u, Cost value);
  /// The Dijkstra-style loop of explore(), until every goal atom has popped.
  template <bool kIsMax>
  void propagate();
  /// Unary operator `u` of ground operator `op` is applicable in `state` (negative conditions too).
  bool applicable(int u, int op, const PackedWord* state) const;

  const GroundTask& task_;
  RelaxationKind kind_;
  CostType cost_type_;
  std::vector<UnaryOperator> unary_;
  std::vector<int> pre_pool_, eff_pool_;
  /// precondition_of_[precondition_of_begin_[a] .. precondition_of_begin_[a + 1]): the unary
  /// operators with atom a as precondition.
  std::vector<int> precondition_of_begin_, precondition_of_;
  std::vector<int> no_precondition_;
  std::vector<Counter> initial_counters_;
  // Scratch, reset per evaluation.
  std::vector<Cost> atom_cost_;
  std::vector<int> supporter_;
  std::vector<Counter> counters_;
  std::vector<char> marked_atom_;
  std::vector<char> marked_op_;
  std::vector<int> relaxed_plan_;
  std::vector<int> stack_, touched_;
  std::unique_ptr<detail::BucketQueue> queue_;
};

}  // namespace tamp::pddl
