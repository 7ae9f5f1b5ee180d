#pragma once
// Graphviz DOT of one AND/OR graph and of a whole network.
//
// A hyper-arc is drawn as a small point with an undirected edge from each child and an arrow to
// its parent, so AND arcs (several children) read as converging edges and OR alternatives as
// several points into one node. Success terminals are green double circles, failure terminals
// red; achieved nodes are filled; executed hyper-arcs are bold and blue. A network is drawn left
// to right, one cluster per graph, with the transitions (failure / retry) between them.

#include <ostream>

#include "tamp/idan/graph_network.h"

namespace tamp::idan {

/// The structure of `graph` alone.
void writeDot(std::ostream& out, const AndOrGraph& graph);
/// One augmented graph with its run-time state.
void writeDot(std::ostream& out, const AugmentedGraph& instance);

struct NetworkDotOptions {
  /// Deep networks are cut: the first and last max_graphs/2 graphs are drawn, the rest elided.
  std::size_t max_graphs = 40;
};
/// The whole network: finished graphs from their summaries, then the live graph.
void writeNetworkDot(std::ostream& out, const GraphNetwork& network,
                     const NetworkDotOptions& options = {});

}  // namespace tamp::idan
