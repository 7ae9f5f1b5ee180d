#include "tamp/idan/graph_network.h"

#include <cassert>

namespace tamp::idan {

std::string_view toString(GraphOutcome outcome) {
  switch (outcome) {
    case GraphOutcome::kSolved:
      return "solved";
    case GraphOutcome::kFailureTerminal:
      return "failure";
    case GraphOutcome::kRetry:
      return "retry";
    case GraphOutcome::kNoFeasibleTransition:
      return "no_feasible_transition";
  }
  return "?";
}

std::string_view toString(NetworkStatus status) {
  switch (status) {
    case NetworkStatus::kNotStarted:
      return "not_started";
    case NetworkStatus::kRunning:
      return "running";
    case NetworkStatus::kSolved:
      return "solved";
    case NetworkStatus::kDepthLimit:
      return "depth_limit";
    case NetworkStatus::kNoFeasibleTransition:
      return "no_feasible_transition";
  }
  return "?";
}

GraphNetwork::GraphNetwork(std::shared_ptr<const AndOrGraph> graph, std::size_t depth_limit,
                           NetworkReset reset)
    : graph_(graph), depth_limit_(depth_limit), current_(std::move(graph), 0, 0) {
  if (depth_limit_ == 0) throw GraphError("depth limit must be at least 1");
  if (reset == NetworkReset::kReplayAll) replay_.emplace();
}

void GraphNetwork::start(ConfigurationId configuration) {
  summaries_.clear();
  executed_.clear();
  if (replay_) replay_.emplace();
  current_.reset(0, configuration);
  started_ = true;
  live_ = true;
  status_ = NetworkStatus::kRunning;
}

void GraphNetwork::finishCurrent(GraphOutcome outcome, ConfigurationId next_configuration) {
  assert(status_ == NetworkStatus::kRunning);
  const auto executed = current_.executedArcs();
  summaries_.push_back(GraphSummary{current_.configuration(),
                                    static_cast<std::uint32_t>(executed_.size()),
                                    static_cast<std::uint32_t>(executed.size()), outcome});
  executed_.insert(executed_.end(), executed.begin(), executed.end());
  live_ = false;

  switch (outcome) {
    case GraphOutcome::kSolved:
      status_ = NetworkStatus::kSolved;
      return;
    case GraphOutcome::kNoFeasibleTransition:
      status_ = NetworkStatus::kNoFeasibleTransition;
      return;
    case GraphOutcome::kFailureTerminal:
    case GraphOutcome::kRetry:
      break;
  }
  if (summaries_.size() >= depth_limit_) {
    status_ = NetworkStatus::kDepthLimit;
    return;
  }
  if (replay_) replay_->onGraphFinished(current_);
  current_.reset(summaries_.size(), next_configuration);
  live_ = true;
}

std::span<const ArcId> GraphNetwork::executedArcs(const GraphSummary& summary) const {
  return {executed_.data() + summary.first_executed, summary.num_executed};
}

std::size_t GraphNetwork::memoryBytes() const {
  return sizeof(*this) + summaries_.capacity() * sizeof(GraphSummary) +
         executed_.capacity() * sizeof(ArcId) + current_.memoryBytes() - sizeof(current_) +
         (replay_ ? replay_->memoryBytes() : 0);
}

}  // namespace tamp::idan
