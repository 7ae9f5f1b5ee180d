#pragma once
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

/// 0 in goal states, otherwise the cheapest operator cost (as Fast Downward's blind heuristic).
class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const GroundTask& task, CostType cost_type = CostType::kNormal);
  Cost evaluate(const PackedWord* state) override;
  std::string name() const override { return "blind"; }
  bool isAdmissible() const override { return true; }

 private:
  const GroundTask& task_;
  Cost min_cost_ = 0;
};

}  // namespace tamp::pddl
