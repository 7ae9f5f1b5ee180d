#include "tamp/idan/task_planner.h"

#include <cassert>

namespace tamp::idan {

TaskPlanner::TaskPlanner(std::shared_ptr<const AndOrGraph> graph, TaskPlannerOptions options)
    : network_(graph, options.depth_limit, options.reset), search_(*graph) {}

void TaskPlanner::newAugmentedGraph(ConfigurationId configuration) {
  configuration_ = configuration;
  network_.start(configuration);
  invalidate();
}

void TaskPlanner::refresh() {
  if (cache_valid_) return;
  feasible_.clear();
  optimal_.clear();
  if (network_.status() == NetworkStatus::kRunning) {
    search_.feasibleTransitions(network_.current(), feasible_);
    search_.nextOptimalTransitions(network_.current(), feasible_, optimal_);
  }
  cache_valid_ = true;
}

std::span<const ArcId> TaskPlanner::feasibleTransitions() {
  refresh();
  return feasible_;
}

std::span<const ArcId> TaskPlanner::nextOptimalTransitions() {
  refresh();
  return optimal_;
}

void TaskPlanner::markInfeasible(ArcId arc) {
  network_.current().markInfeasible(arc);
  invalidate();
}

void TaskPlanner::setArcCost(ArcId arc, double cost) {
  network_.current().setArcCost(arc, cost);
  invalidate();
}

UpdateEffect TaskPlanner::finish(GraphOutcome outcome, ConfigurationId next) {
  invalidate();
  network_.finishCurrent(outcome, next);
  switch (network_.status()) {
    case NetworkStatus::kSolved:
      return UpdateEffect::kSolved;
    case NetworkStatus::kRunning:
      return UpdateEffect::kGrewGraph;
    default:
      return UpdateEffect::kNetworkEnded;
  }
}

UpdateEffect TaskPlanner::update(ArcId arc, ConfigurationId new_configuration) {
  assert(network_.status() == NetworkStatus::kRunning);
  configuration_ = new_configuration;
  const NodeId parent = network_.current().recordExecution(arc);
  invalidate();
  switch (network_.graph().node(parent).terminal) {
    case Terminal::kSuccess:
      return finish(GraphOutcome::kSolved, new_configuration);
    case Terminal::kFailure:
      return finish(GraphOutcome::kFailureTerminal, new_configuration);
    case Terminal::kNone:
      break;
  }
  return UpdateEffect::kAdvanced;
}

UpdateEffect TaskPlanner::retry() {
  assert(network_.status() == NetworkStatus::kRunning);
  return finish(GraphOutcome::kRetry, configuration_);
}

void TaskPlanner::reportNoTransition() {
  assert(network_.status() == NetworkStatus::kRunning);
  finish(GraphOutcome::kNoFeasibleTransition, configuration_);
}

}  // namespace tamp::idan
