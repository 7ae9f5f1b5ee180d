#pragma once
// The Task Planner module of TMP-IDAN (paper Fig. "System's architecture", Workflow 1): the
// Augmented AND/OR Graph module (NAG, Update) and the Graph Net Search module (GFTS, FNOTS)
// behind one facade that the TMP-IDAN loop calls:
//
//   planner.newAugmentedGraph(kb.configuration());
//   while (planner.status() == NetworkStatus::kRunning) {
//     if (planner.nextOptimalTransitions().empty()) { planner.reportNoTransition(); break; }
//     bool moved = false;
//     for (ArcId arc : planner.nextOptimalTransitions())          // copy: update() changes it
//       if (auto nc = tmpInterface.execute(arc)) { planner.update(arc, *nc); moved = true; break; }
//     if (!moved) planner.retry();                                 // all NULL: retry graph
//   }
//
// Per step the work is linear in the size of one graph and independent of the network depth.

#include <memory>
#include <span>
#include <vector>

#include "tamp/idan/graph_net_search.h"
#include "tamp/idan/graph_network.h"

namespace tamp::idan {

struct TaskPlannerOptions {
  /// The depth limit l of the completeness argument (paper section 5.1.3).
  std::size_t depth_limit = 100'000;
  /// How the network makes its next graph (replaying_reset.h).
  NetworkReset reset = NetworkReset::kInPlace;
};

/// What one update did to the network.
enum class UpdateEffect : std::uint8_t {
  kAdvanced,     ///< a non-terminal node was achieved; the same graph goes on
  kSolved,       ///< a success terminal was reached: the network is solved
  kGrewGraph,    ///< a failure terminal (or a retry) ended the graph; the next one is live
  kNetworkEnded  ///< the graph ended and the depth limit stopped the network
};

class TaskPlanner {
 public:
  explicit TaskPlanner(std::shared_ptr<const AndOrGraph> graph, TaskPlannerOptions options = {});

  /// NAG: starts the network with its first augmented graph bound to `configuration`.
  void newAugmentedGraph(ConfigurationId configuration);

  /// GFTS on the live graph (cached until the graph changes).
  std::span<const ArcId> feasibleTransitions();
  /// FNOTS: the feasible transitions on a cheapest remaining solution; all ties, by arc id.
  std::span<const ArcId> nextOptimalTransitions();

  /// The motion level found no motion for `arc`: the search moves to the next cheapest choice.
  void markInfeasible(ArcId arc);
  /// Run-time cost update of `arc` in the live graph.
  void setArcCost(ArcId arc, double cost);

  /// Update(nc): `arc` was executed and the workspace is now `new_configuration`.
  UpdateEffect update(ArcId arc, ConfigurationId new_configuration);
  /// Every candidate motion of every optimal transition failed (all nc = NULL): a retry graph
  /// with the same configuration.
  UpdateEffect retry();
  /// The live graph has no optimal transition left (Workflow 1, line 8: exit).
  void reportNoTransition();

  NetworkStatus status() const { return network_.status(); }
  ConfigurationId currentConfiguration() const { return configuration_; }
  const GraphNetwork& network() const { return network_; }
  const AugmentedGraph& currentGraph() const { return network_.current(); }
  /// The search of the live graph (costs-to-go after nextOptimalTransitions()).
  const GraphNetSearch& search() const { return search_; }

 private:
  UpdateEffect finish(GraphOutcome outcome, ConfigurationId next);
  void invalidate() { cache_valid_ = false; }
  void refresh();

  GraphNetwork network_;
  GraphNetSearch search_;
  ConfigurationId configuration_ = 0;
  bool cache_valid_ = false;
  std::vector<ArcId> feasible_;
  std::vector<ArcId> optimal_;
};

}  // namespace tamp::idan
