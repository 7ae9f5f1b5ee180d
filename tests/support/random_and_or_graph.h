#pragma once
// Seeded random AND/OR DAGs for tests and benchmarks.
//
// Nodes are created in topological order after a root; every other node gets 1..max_arcs_into
// hyper-arcs whose 1..max_children children are earlier nodes, so every node is derivable from
// the root. Integer costs in [0, max_cost] make ties common, which the tests want.

#include <cstdint>
#include <memory>
#include <random>

#include "tamp/idan/and_or_graph.h"

namespace tamp::test {

struct RandomGraphOptions {
  std::size_t nodes = 10;  ///< including the root
  std::size_t max_arcs_into = 3;
  std::size_t max_children = 3;
  int max_cost = 3;
  double terminal_probability = 0.25;  ///< per node; the last node is always a success
};

std::shared_ptr<const idan::AndOrGraph> randomAndOrGraph(std::mt19937_64& rng,
                                                         const RandomGraphOptions& options);

}  // namespace tamp::test
