#include "tamp/idan/graph_net_search.h"

#include <algorithm>
#include <cmath>

namespace tamp::idan {

bool sameCost(double a, double b) {
  if (a == b) return true;  // also equal infinities
  if (std::isinf(a) || std::isinf(b)) return false;
  return std::abs(a - b) <=
         GraphNetSearch::kCostTolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

GraphNetSearch::GraphNetSearch(const AndOrGraph& graph)
    : cost_(graph.numNodes(), kInfiniteCost),
      node_on_optimal_(graph.numNodes(), 0),
      arc_on_optimal_(graph.numArcs(), 0) {}

void GraphNetSearch::feasibleTransitions(const AugmentedGraph& instance,
                                         std::vector<ArcId>& out) const {
  const AndOrGraph& g = instance.graph();
  out.clear();
  for (ArcId a = 0; a < g.numArcs(); ++a) {
    if (instance.isInfeasible(a) || instance.isAchieved(g.arc(a).parent)) continue;
    const auto children = g.childrenOf(a);
    if (std::all_of(children.begin(), children.end(),
                    [&](NodeId c) { return instance.isAchieved(c); }))
      out.push_back(a);
  }
}

void GraphNetSearch::propagate(const AugmentedGraph& instance) {
  const AndOrGraph& g = instance.graph();
  // Bottom-up: children precede parents in the topological order.
  for (NodeId v : g.topologicalOrder()) {
    if (instance.isAchieved(v)) {
      cost_[v] = 0.0;
      continue;
    }
    double best = kInfiniteCost;
    for (ArcId a : g.arcsInto(v)) {
      if (instance.isInfeasible(a)) continue;
      double c = instance.arcCost(a);
      for (NodeId child : g.childrenOf(a)) c += cost_[child];
      best = std::min(best, c);
    }
    cost_[v] = best + g.node(v).cost;
  }

  best_ = kInfiniteCost;
  for (NodeId t : g.terminals()) best_ = std::min(best_, cost_[t]);

  // Top-down: from every cheapest terminal through every arc that attains its node's cost.
  std::fill(node_on_optimal_.begin(), node_on_optimal_.end(), 0);
  std::fill(arc_on_optimal_.begin(), arc_on_optimal_.end(), 0);
  if (std::isinf(best_)) return;
  for (NodeId t : g.terminals())
    if (sameCost(cost_[t], best_)) node_on_optimal_[t] = 1;
  const auto order = g.topologicalOrder();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const NodeId v = *it;
    if (!node_on_optimal_[v] || instance.isAchieved(v)) continue;
    const double through_arcs = cost_[v] - g.node(v).cost;
    for (ArcId a : g.arcsInto(v)) {
      if (instance.isInfeasible(a)) continue;
      double c = instance.arcCost(a);
      for (NodeId child : g.childrenOf(a)) c += cost_[child];
      if (!sameCost(c, through_arcs)) continue;
      arc_on_optimal_[a] = 1;
      for (NodeId child : g.childrenOf(a)) node_on_optimal_[child] = 1;
    }
  }
}

void GraphNetSearch::nextOptimalTransitions(const AugmentedGraph& instance,
                                            std::span<const ArcId> feasible,
                                            std::vector<ArcId>& out) {
  propagate(instance);
  out.clear();
  for (ArcId a : feasible)
    if (arc_on_optimal_[a]) out.push_back(a);
}

}  // namespace tamp::idan
