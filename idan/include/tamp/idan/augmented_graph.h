#pragma once
// One instance G^a_i of an AND/OR graph in a network (paper section 4, Definition of the
// augmented AND/OR graph): the shared structure plus the root `INIT#i` bound to a workspace
// configuration, and the run-time state of this instance: achieved nodes, executed hyper-arcs,
// hyper-arcs the motion level marked infeasible, and hyper-arc costs updated at run time.
//
// reset() re-binds the instance to the next graph of the network in O(n) without allocating,
// which is how a network of any depth keeps only one live graph.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tamp/idan/and_or_graph.h"

namespace tamp::idan {

class AugmentedGraph {
 public:
  AugmentedGraph(std::shared_ptr<const AndOrGraph> graph, std::size_t index,
                 ConfigurationId configuration);

  /// Makes this the fresh instance `index` bound to `configuration`: start leaves (the root
  /// among them) achieved, nothing executed or infeasible, costs as in the graph.
  void reset(std::size_t index, ConfigurationId configuration);

  const AndOrGraph& graph() const { return *graph_; }
  const std::shared_ptr<const AndOrGraph>& sharedGraph() const { return graph_; }
  /// Position in the network, 0-based (the paper's i in G^a_i).
  std::size_t index() const { return index_; }
  /// The configuration the root is bound to.
  ConfigurationId configuration() const { return configuration_; }
  /// "INIT#i" (the root's name with the index), or "#i" when the graph has no root.
  std::string rootLabel() const;

  bool isAchieved(NodeId node) const { return achieved_[node] != 0; }
  bool isInfeasible(ArcId arc) const { return infeasible_[arc] != 0; }
  /// The motion level found no motion for `arc` in this configuration; the search avoids it.
  void markInfeasible(ArcId arc) { infeasible_[arc] = 1; }
  double arcCost(ArcId arc) const { return arc_cost_[arc]; }
  /// Run-time cost update (e.g. the cost of the motion plan found for the arc).
  void setArcCost(ArcId arc, double cost) { arc_cost_[arc] = cost; }

  /// The arc was executed: its parent is achieved. Returns the parent.
  NodeId recordExecution(ArcId arc);
  std::span<const ArcId> executedArcs() const { return executed_; }
  /// The terminal node achieved last, if an executed arc reached one.
  std::optional<NodeId> reachedTerminal() const { return reached_terminal_; }

  /// Bytes held by this instance (buffers, not the shared structure).
  std::size_t memoryBytes() const;

 private:
  std::shared_ptr<const AndOrGraph> graph_;
  std::size_t index_ = 0;
  ConfigurationId configuration_ = 0;
  std::vector<char> achieved_;
  std::vector<char> infeasible_;
  std::vector<double> arc_cost_;
  std::vector<ArcId> executed_;
  std::optional<NodeId> reached_terminal_;
};

}  // namespace tamp::idan
