#include "tamp/idan/augmented_graph.h"

#include <algorithm>

namespace tamp::idan {

AugmentedGraph::AugmentedGraph(std::shared_ptr<const AndOrGraph> graph, std::size_t index,
                               ConfigurationId configuration)
    : graph_(std::move(graph)) {
  reset(index, configuration);
}

void AugmentedGraph::reset(std::size_t index, ConfigurationId configuration) {
  index_ = index;
  configuration_ = configuration;
  achieved_.assign(graph_->numNodes(), 0);
  for (NodeId leaf : graph_->startLeaves()) achieved_[leaf] = 1;
  infeasible_.assign(graph_->numArcs(), 0);
  arc_cost_.resize(graph_->numArcs());
  for (ArcId a = 0; a < graph_->numArcs(); ++a) arc_cost_[a] = graph_->arc(a).cost;
  executed_.clear();
  reached_terminal_.reset();
}

std::string AugmentedGraph::rootLabel() const {
  const std::string base = graph_->root() ? graph_->node(*graph_->root()).name : std::string();
  return base + "#" + std::to_string(index_);
}

NodeId AugmentedGraph::recordExecution(ArcId arc) {
  const NodeId parent = graph_->arc(arc).parent;
  achieved_[parent] = 1;
  executed_.push_back(arc);
  if (graph_->node(parent).terminal != Terminal::kNone) reached_terminal_ = parent;
  return parent;
}

std::size_t AugmentedGraph::memoryBytes() const {
  return sizeof(*this) + achieved_.capacity() + infeasible_.capacity() +
         arc_cost_.capacity() * sizeof(double) + executed_.capacity() * sizeof(ArcId);
}

}  // namespace tamp::idan
