#pragma once
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

/// Number of goal literals that do not hold; inadmissible under non-unit costs (and in general).
class GoalCountHeuristic final : public Heuristic {
 public:
  explicit GoalCountHeuristic(const GroundTask& task) : task_(task) {}
  Cost evaluate(const PackedWord* state) override;
  std::string name() const override { return "goalcount"; }

 private:
  const GroundTask& task_;
};

}  // namespace tamp::pddl
