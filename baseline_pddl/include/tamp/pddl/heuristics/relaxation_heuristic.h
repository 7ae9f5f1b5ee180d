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
  struct UnaryOperator {
    std::vector<int> precondition;
    std::vector<int> effects;
    Cost cost;
    int op;  ///< the ground operator it came from
  };

  /// Runs the exploration; returns false if some goal atom is unreachable.
  bool explore(const PackedWord* state);
  /// Unary operator `u` of ground operator `op` is applicable in `state` (negative conditions too).
  bool applicable(int u, int op, const PackedWord* state) const;

  const GroundTask& task_;
  RelaxationKind kind_;
  CostType cost_type_;
  std::vector<UnaryOperator> unary_;
  std::vector<std::vector<int>> precondition_of_;
  std::vector<int> no_precondition_;
  // Scratch, reset per evaluation.
  std::vector<Cost> atom_cost_;
  std::vector<int> supporter_;
  std::vector<int> unsatisfied_;
  std::vector<Cost> unary_cost_;
  std::vector<char> marked_atom_;
  std::vector<char> marked_op_;
  std::vector<int> relaxed_plan_;
  std::unique_ptr<detail::BucketQueue> queue_;
};

}  // namespace tamp::pddl
