#pragma once
// Graph-net search (paper section 5.1, Workflow 1): GetFeasibleTransitionsStates (GFTS) and
// FindNextOptimalTransitionsStates (FNOTS) on the current augmented graph.
//
// Cost model (AO*, Nilsson; Martelli & Montanari): the cost-to-go of a node is 0 when it is
// achieved, otherwise its node cost plus the cheapest, over the usable hyper-arcs into it, of the
// arc's cost plus the sum of its children's costs-to-go (AND sums, OR takes the minimum; a
// shared sub-graph counts once per use, i.e. the cost of the unfolded solution tree). A hyper-arc
// is usable unless the motion level marked it infeasible. The remaining solution is the cheapest
// reachable terminal, success or failure (a failure node's cost stands for continuing in a further
// graph). Costs are propagated bottom-up along the precomputed topological order and the optimal
// solution is marked top-down, so a step is linear in the size of the graph and never enumerates
// solution paths. Ties (relative tolerance kCostTolerance) are all kept.

#include <span>
#include <vector>

#include "tamp/idan/augmented_graph.h"

namespace tamp::idan {

class GraphNetSearch {
 public:
  static constexpr double kCostTolerance = 1e-9;

  /// Sizes scratch buffers for `graph`; the search can then serve every graph of a network.
  explicit GraphNetSearch(const AndOrGraph& graph);

  /// GFTS: usable hyper-arcs whose children are all achieved and whose parent is not, by id.
  void feasibleTransitions(const AugmentedGraph& instance, std::vector<ArcId>& out) const;

  /// Recomputes costs-to-go and the optimal remaining solutions of `instance`.
  void propagate(const AugmentedGraph& instance);

  /// FNOTS: those of `feasible` that lie on a cheapest remaining solution, in the given order.
  /// Calls propagate() first.
  void nextOptimalTransitions(const AugmentedGraph& instance, std::span<const ArcId> feasible,
                              std::vector<ArcId>& out);

  /// After propagate(): cost-to-go of `node` (kInfiniteCost when it cannot be reached).
  double costToGo(NodeId node) const { return cost_[node]; }
  /// After propagate(): cost of the cheapest remaining solution (kInfiniteCost when none).
  double remainingCost() const { return best_; }
  /// After propagate(): whether `arc` lies on some cheapest remaining solution.
  bool onOptimalSolution(ArcId arc) const { return arc_on_optimal_[arc] != 0; }

 private:
  std::vector<double> cost_;
  std::vector<char> node_on_optimal_;
  std::vector<char> arc_on_optimal_;
  double best_ = kInfiniteCost;
};

/// Equal within GraphNetSearch::kCostTolerance (relative, and absolute near zero).
bool sameCost(double a, double b);

}  // namespace tamp::idan
