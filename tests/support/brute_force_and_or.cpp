#include "brute_force_and_or.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "tamp/idan/graph_net_search.h"

namespace tamp::test {

using idan::ArcId;
using idan::NodeId;

namespace {

std::vector<std::vector<ArcId>> usableArcs(const idan::AugmentedGraph& instance) {
  const idan::AndOrGraph& g = instance.graph();
  std::vector<std::vector<ArcId>> usable(g.numNodes());
  for (NodeId v = 0; v < g.numNodes(); ++v) {
    if (instance.isAchieved(v)) continue;
    for (ArcId a : g.arcsInto(v))
      if (!instance.isInfeasible(a)) usable[v].push_back(a);
  }
  return usable;
}

}  // namespace

double countPolicies(const idan::AugmentedGraph& instance) {
  double count = 1;
  for (const auto& arcs : usableArcs(instance))
    if (!arcs.empty()) count *= static_cast<double>(arcs.size());
  return count;
}

BruteForceResult bruteForceOptimal(const idan::AugmentedGraph& instance) {
  const idan::AndOrGraph& g = instance.graph();
  const auto usable = usableArcs(instance);
  std::vector<std::size_t> choice(g.numNodes(), 0);
  BruteForceResult result;

  // Cost of the unfolded solution tree below v under the current policy. Memoised per policy:
  // with the policy fixed, every occurrence of a node unfolds into the same subtree.
  std::vector<double> memo(g.numNodes());
  std::vector<char> known(g.numNodes());
  std::function<double(NodeId)> treeCost = [&](NodeId v) -> double {
    if (instance.isAchieved(v)) return 0.0;
    if (usable[v].empty()) return idan::kInfiniteCost;
    if (known[v]) return memo[v];
    const ArcId a = usable[v][choice[v]];
    double c = g.node(v).cost + instance.arcCost(a);
    for (NodeId child : g.childrenOf(a)) c += treeCost(child);
    known[v] = 1;
    return memo[v] = c;
  };
  std::function<void(NodeId, std::set<ArcId>&)> collect = [&](NodeId v, std::set<ArcId>& out) {
    if (instance.isAchieved(v)) return;
    const ArcId a = usable[v][choice[v]];
    out.insert(a);
    for (NodeId child : g.childrenOf(a)) collect(child, out);
  };

  std::vector<NodeId> choosers;
  for (NodeId v = 0; v < g.numNodes(); ++v)
    if (usable[v].size() > 1) choosers.push_back(v);
  while (true) {
    ++result.policies;
    std::fill(known.begin(), known.end(), 0);
    for (NodeId t : g.terminals()) {
      const double c = treeCost(t);
      if (std::isinf(c)) continue;
      if (c < result.best_cost && !idan::sameCost(c, result.best_cost)) {
        result.best_cost = c;
        result.arcs_on_optimal.clear();
      }
      if (idan::sameCost(c, result.best_cost)) collect(t, result.arcs_on_optimal);
    }
    // Next policy: odometer over the nodes that have a choice.
    std::size_t k = 0;
    for (; k < choosers.size(); ++k) {
      if (++choice[choosers[k]] < usable[choosers[k]].size()) break;
      choice[choosers[k]] = 0;
    }
    if (k == choosers.size()) break;
  }
  return result;
}

}  // namespace tamp::test
