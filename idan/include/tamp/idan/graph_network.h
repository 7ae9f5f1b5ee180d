#pragma once
// An AND/OR graph network Γ = <G, T> (paper section 4, Definition of the network and
// Proposition 1): a sequence of augmented graphs G^a_1 .. G^a_d, grown one graph at a time.
//
// A graph ends in one of three ways: it reaches a success terminal (the network is solved at
// depth d = its position), it reaches a failure terminal (the next graph is bound to the new
// configuration), or every motion plan of the chosen hyper-arcs failed (a retry graph with the
// same configuration). A depth limit l ends the network unsolved after graph l. Only the current
// graph is live; each finished graph keeps a compact GraphSummary, so memory per graph is a few
// bytes plus its executed hyper-arcs, independent of the depth.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "tamp/idan/augmented_graph.h"
#include "tamp/idan/replaying_reset.h"

namespace tamp::idan {

/// How one graph of the network ended.
enum class GraphOutcome : std::uint8_t {
  kSolved,               ///< reached a success terminal
  kFailureTerminal,      ///< reached a failure terminal: next graph has a new configuration
  kRetry,                ///< all motion plans failed: next graph has the same configuration
  kNoFeasibleTransition  ///< nothing left to try in this graph (Workflow 1, line 8: exit)
};

enum class NetworkStatus : std::uint8_t {
  kNotStarted,
  kRunning,
  kSolved,
  kDepthLimit,           ///< graph `depth_limit` ended unsolved
  kNoFeasibleTransition  ///< the current graph had no feasible transition left
};

std::string_view toString(GraphOutcome outcome);
std::string_view toString(NetworkStatus status);

/// What a finished graph keeps. Executed arcs live in one flat array of the network.
struct GraphSummary {
  ConfigurationId configuration = 0;
  std::uint32_t first_executed = 0;
  std::uint32_t num_executed = 0;
  GraphOutcome outcome = GraphOutcome::kSolved;
};

class GraphNetwork {
 public:
  /// `reset`: how the next graph is made (replaying_reset.h); the network's choices are the
  /// same either way.
  GraphNetwork(std::shared_ptr<const AndOrGraph> graph, std::size_t depth_limit,
               NetworkReset reset = NetworkReset::kInPlace);

  /// NAG for the first graph: G^a_1 bound to `configuration`.
  void start(ConfigurationId configuration);

  /// Ends the current graph with `outcome`. Unless that solves the network, ends it, or the depth
  /// limit is reached, grows the next graph bound to `next_configuration` (on a retry, the
  /// caller passes the unchanged current configuration).
  void finishCurrent(GraphOutcome outcome, ConfigurationId next_configuration);

  NetworkStatus status() const { return status_; }
  /// Number of graphs created so far; when solved, the depth d at which it was solved.
  std::size_t depth() const { return started_ ? summaries_.size() + (live_ ? 1 : 0) : 0; }
  std::size_t depthLimit() const { return depth_limit_; }
  const AndOrGraph& graph() const { return *graph_; }

  /// The live graph; valid while status() is kRunning.
  AugmentedGraph& current() { return current_; }
  const AugmentedGraph& current() const { return current_; }

  /// Summaries of the finished graphs, in order.
  std::span<const GraphSummary> finishedGraphs() const { return summaries_; }
  std::span<const ArcId> executedArcs(const GraphSummary& summary) const;

  /// Bytes held by the network: summaries, executed arcs and the live graph's buffers (and
  /// with kReplayAll every kept graph).
  std::size_t memoryBytes() const;
  NetworkReset reset() const { return replay_ ? NetworkReset::kReplayAll : NetworkReset::kInPlace; }
  /// The replaying reset's work so far; null with kInPlace.
  const ReplayingReset* replayingReset() const { return replay_ ? &*replay_ : nullptr; }

 private:
  std::shared_ptr<const AndOrGraph> graph_;
  std::size_t depth_limit_;
  AugmentedGraph current_;
  bool started_ = false;
  bool live_ = false;
  NetworkStatus status_ = NetworkStatus::kNotStarted;
  std::vector<GraphSummary> summaries_;
  std::vector<ArcId> executed_;
  std::optional<ReplayingReset> replay_;
};

}  // namespace tamp::idan
