#pragma once
// Brute-force reference for graph-net search: enumerates every policy (one usable hyper-arc
// chosen per unachieved node), evaluates the cost of the solution tree each policy induces for
// every terminal, and collects the hyper-arcs of all cheapest solution trees. Exponential in the
// number of OR choices: only for small graphs in tests.

#include <set>

#include "tamp/idan/augmented_graph.h"

namespace tamp::test {

struct BruteForceResult {
  double best_cost = idan::kInfiniteCost;
  std::set<idan::ArcId> arcs_on_optimal;  ///< arcs of every cheapest solution tree
  std::size_t policies = 0;
};

/// Number of policies enumerate would visit (product of usable in-degrees).
double countPolicies(const idan::AugmentedGraph& instance);

BruteForceResult bruteForceOptimal(const idan::AugmentedGraph& instance);

}  // namespace tamp::test
