#include "random_and_or_graph.h"

#include <algorithm>
#include <string>

namespace tamp::test {

using idan::NodeId;
using idan::Terminal;

std::shared_ptr<const idan::AndOrGraph> randomAndOrGraph(std::mt19937_64& rng,
                                                         const RandomGraphOptions& options) {
  idan::AndOrGraphBuilder builder("random");
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cost(0, options.max_cost);
  const NodeId root = builder.addRoot("INIT");
  std::vector<NodeId> nodes{root};
  for (std::size_t v = 1; v < options.nodes; ++v) {
    Terminal terminal = Terminal::kNone;
    if (v + 1 == options.nodes)
      terminal = Terminal::kSuccess;
    else if (unit(rng) < options.terminal_probability)
      terminal = unit(rng) < 0.5 ? Terminal::kSuccess : Terminal::kFailure;
    nodes.push_back(builder.addNode("n" + std::to_string(v), terminal, cost(rng)));
  }
  int arc_count = 0;
  for (std::size_t v = 1; v < options.nodes; ++v) {
    const std::size_t arcs = 1 + rng() % options.max_arcs_into;
    for (std::size_t k = 0; k < arcs; ++k) {
      const std::size_t want = 1 + rng() % std::min(options.max_children, v);
      std::vector<NodeId> children;
      while (children.size() < want) {
        const NodeId c = nodes[rng() % v];
        if (std::find(children.begin(), children.end(), c) == children.end()) children.push_back(c);
      }
      const std::string name = "a" + std::to_string(arc_count++);
      if (children.size() == 1 && children[0] == root)
        builder.addAugmentedArc(name, nodes[v], cost(rng));
      else
        builder.addArc(name, std::move(children), nodes[v], cost(rng));
    }
  }
  return builder.build();
}

}  // namespace tamp::test
