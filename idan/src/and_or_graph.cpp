#include "tamp/idan/and_or_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace tamp::idan {

std::string_view toString(Terminal terminal) {
  switch (terminal) {
    case Terminal::kSuccess:
      return "success";
    case Terminal::kFailure:
      return "failure";
    case Terminal::kNone:
      break;
  }
  return "none";
}

std::optional<NodeId> AndOrGraph::findNode(std::string_view name) const {
  auto it = node_index_.find(std::string(name));
  if (it == node_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<ArcId> AndOrGraph::findArc(std::string_view name) const {
  auto it = arc_index_.find(std::string(name));
  if (it == arc_index_.end()) return std::nullopt;
  return it->second;
}

std::span<const ArcId> AndOrGraph::arcsInto(NodeId node) const {
  return {into_arcs_.data() + into_begin_[node], into_arcs_.data() + into_begin_[node + 1]};
}

std::span<const NodeId> AndOrGraph::childrenOf(ArcId arc) const {
  return {child_nodes_.data() + child_begin_[arc], child_nodes_.data() + child_begin_[arc + 1]};
}

AndOrGraphBuilder::AndOrGraphBuilder(std::string name) : graph_(new AndOrGraph()) {
  graph_->name_ = std::move(name);
}

NodeId AndOrGraphBuilder::addNode(std::string name, Terminal terminal, double cost) {
  const auto id = static_cast<NodeId>(graph_->nodes_.size());
  if (!graph_->node_index_.emplace(name, id).second) duplicates_.push_back({name, id, {}});
  graph_->nodes_.push_back(Node{std::move(name), terminal, cost});
  return id;
}

NodeId AndOrGraphBuilder::addRoot(std::string name) {
  const NodeId id = addNode(std::move(name));
  if (graph_->root_) duplicates_.push_back({"(second root) " + graph_->nodes_[id].name, id, {}});
  graph_->root_ = id;
  return id;
}

ArcId AndOrGraphBuilder::addArc(std::string name, std::vector<NodeId> children, NodeId parent,
                                double cost, std::vector<Action> actions) {
  const auto id = static_cast<ArcId>(graph_->arcs_.size());
  if (!graph_->arc_index_.emplace(name, id).second) duplicates_.push_back({name, {}, id});
  graph_->arcs_.push_back(
      HyperArc{std::move(name), std::move(children), parent, cost, std::move(actions), false});
  return id;
}

ArcId AndOrGraphBuilder::addAugmentedArc(std::string name, NodeId parent, double cost,
                                         std::vector<Action> actions) {
  if (!graph_->root_) throw GraphError("augmented hyper-arc '" + name + "' added before the root");
  const ArcId id = addArc(std::move(name), {*graph_->root_}, parent, cost, std::move(actions));
  graph_->arcs_[id].augmented = true;
  return id;
}

std::optional<NodeId> AndOrGraphBuilder::findNode(std::string_view name) const {
  return graph_->findNode(name);
}

std::optional<GraphDefect> AndOrGraphBuilder::findLocalDefect() const {
  using Kind = GraphDefect::Kind;
  const AndOrGraph& g = *graph_;
  if (!duplicates_.empty()) {
    const Duplicate& dup = duplicates_.front();
    return GraphDefect{Kind::kDuplicateName, dup.node, dup.arc,
                       "duplicate name '" + dup.name + "'"};
  }
  for (NodeId n = 0; n < g.nodes_.size(); ++n) {
    const Node& node = g.nodes_[n];
    if (!(node.cost >= 0.0) || std::isinf(node.cost))
      return GraphDefect{Kind::kNegativeCost, n, std::nullopt,
                         "node '" + node.name + "' has cost " + std::to_string(node.cost) +
                             ", expected a finite cost >= 0"};
  }
  for (ArcId a = 0; a < g.arcs_.size(); ++a) {
    const HyperArc& arc = g.arcs_[a];
    if (!(arc.cost >= 0.0) || std::isinf(arc.cost))
      return GraphDefect{Kind::kNegativeCost, std::nullopt, a,
                         "hyper-arc '" + arc.name + "' has cost " + std::to_string(arc.cost) +
                             ", expected a finite cost >= 0"};
    for (const Action& action : arc.actions)
      if (action.role.empty())
        return GraphDefect{
            Kind::kMissingRole, std::nullopt, a,
            "action '" + action.name + "' of hyper-arc '" + arc.name + "' names no agent role"};
    if (g.root_ && arc.parent == *g.root_)
      return GraphDefect{Kind::kBadRoot, std::nullopt, a,
                         "hyper-arc '" + arc.name + "' leads into the root '" +
                             g.nodes_[*g.root_].name + "', which only starts a graph"};
  }
  if (std::none_of(g.nodes_.begin(), g.nodes_.end(),
                   [](const Node& n) { return n.terminal == Terminal::kSuccess; }))
    return GraphDefect{Kind::kNoSuccessTerminal, std::nullopt, std::nullopt,
                       "graph '" + g.name_ + "' has no success terminal"};
  return std::nullopt;
}

// Kahn's algorithm over child -> parent edges. On a cycle, walks it to name one arc on it.
std::optional<GraphDefect> AndOrGraphBuilder::computeOrder(std::vector<NodeId>& order) const {
  const AndOrGraph& g = *graph_;
  const std::size_t n = g.nodes_.size();
  std::vector<std::vector<ArcId>> arcs_from(n);
  std::vector<std::uint32_t> pending(n, 0);
  for (ArcId a = 0; a < g.arcs_.size(); ++a) {
    for (NodeId c : g.arcs_[a].children) arcs_from[c].push_back(a);
    pending[g.arcs_[a].parent] += static_cast<std::uint32_t>(g.arcs_[a].children.size());
  }
  order.clear();
  for (NodeId v = 0; v < n; ++v)
    if (pending[v] == 0) order.push_back(v);
  for (std::size_t head = 0; head < order.size(); ++head)
    for (ArcId a : arcs_from[order[head]])
      if (--pending[g.arcs_[a].parent] == 0) order.push_back(g.arcs_[a].parent);
  if (order.size() == n) return std::nullopt;

  // Every unordered node has an arc with an unordered child; following those must revisit a node.
  std::vector<char> placed(n, 0);
  for (NodeId v : order) placed[v] = 1;
  NodeId v = 0;
  while (placed[v]) ++v;
  std::vector<int> step_of(n, -1);
  std::vector<ArcId> via;
  for (int step = 0; step_of[v] < 0; ++step) {
    step_of[v] = step;
    ArcId next_arc = 0;
    NodeId next = v;
    for (ArcId a = 0; a < g.arcs_.size() && next == v; ++a) {
      if (g.arcs_[a].parent != v) continue;
      for (NodeId c : g.arcs_[a].children)
        if (!placed[c]) {
          next = c;
          next_arc = a;
          break;
        }
    }
    via.push_back(next_arc);
    v = next;
  }
  const ArcId on_cycle = via[static_cast<std::size_t>(step_of[v])];
  return GraphDefect{
      GraphDefect::Kind::kCycle, v, on_cycle,
      "cycle through node '" + g.nodes_[v].name + "' (hyper-arc '" + g.arcs_[on_cycle].name + "')"};
}

std::optional<GraphDefect> AndOrGraphBuilder::findDefect(bool spec) const {
  if (auto defect = findLocalDefect()) return defect;
  std::vector<NodeId> order;
  if (auto defect = computeOrder(order)) return defect;

  // A node is derivable when it is a start leaf or some arc into it has only derivable children.
  // `clean`: derivable without passing a failure node, which ends the graph where it is reached,
  // so an arc with a failure child never fires. `cost`: the cheapest clean derivation (the
  // cost-to-go from the start, as graph-net search computes it).
  const AndOrGraph& g = *graph_;
  const std::size_t n = g.nodes_.size();
  std::vector<char> has_arc_into(n, 0), derivable(n, 0), clean(n, 0);
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  for (const HyperArc& arc : g.arcs_) has_arc_into[arc.parent] = 1;
  std::vector<std::vector<ArcId>> into(n);
  for (ArcId a = 0; a < g.arcs_.size(); ++a) into[g.arcs_[a].parent].push_back(a);
  for (NodeId v : order) {
    if (g.root_ ? v == *g.root_ : !has_arc_into[v]) {
      derivable[v] = clean[v] = 1;
      cost[v] = 0.0;
      continue;
    }
    for (ArcId a : into[v]) {
      const auto& children = g.arcs_[a].children;
      if (std::all_of(children.begin(), children.end(),
                      [&](NodeId c) { return derivable[c] != 0; }))
        derivable[v] = 1;
      if (!std::all_of(children.begin(), children.end(), [&](NodeId c) {
            return clean[c] != 0 && g.nodes_[c].terminal != Terminal::kFailure;
          }))
        continue;
      clean[v] = 1;
      double sum = g.arcs_[a].cost;
      for (NodeId c : children) sum += cost[c];
      cost[v] = std::min(cost[v], g.nodes_[v].cost + sum);
    }
  }
  const std::string start =
      g.root_ ? "the root '" + g.nodes_[*g.root_].name + "'" : std::string("the start leaves");
  for (NodeId v = 0; v < n; ++v) {
    if (g.nodes_[v].terminal == Terminal::kNone) continue;
    const bool success = g.nodes_[v].terminal == Terminal::kSuccess;
    if (success && !derivable[v])
      return GraphDefect{GraphDefect::Kind::kSuccessUnreachable, v, std::nullopt,
                         "success node '" + g.nodes_[v].name + "' cannot be reached from " + start};
    if (!spec) continue;
    if (success && !clean[v])
      return GraphDefect{GraphDefect::Kind::kSuccessOnlyThroughFailure, v, std::nullopt,
                         "success node '" + g.nodes_[v].name + "' can be reached from " + start +
                             " only through a failure node, which ends the graph"};
    if (clean[v] && std::isinf(cost[v]))
      return GraphDefect{GraphDefect::Kind::kCostOverflow, v, std::nullopt,
                         "the costs on the cheapest way to terminal '" + g.nodes_[v].name +
                             "' sum to infinity; expected smaller costs"};
  }
  return std::nullopt;
}

std::shared_ptr<const AndOrGraph> AndOrGraphBuilder::build() {
  if (auto defect = findDefect()) throw GraphError(defect->message);
  AndOrGraph& g = *graph_;
  computeOrder(g.topological_order_);
  const std::size_t n = g.nodes_.size(), m = g.arcs_.size();

  g.into_begin_.assign(n + 1, 0);
  for (const HyperArc& arc : g.arcs_) ++g.into_begin_[arc.parent + 1];
  for (std::size_t v = 0; v < n; ++v) g.into_begin_[v + 1] += g.into_begin_[v];
  g.into_arcs_.assign(m, 0);
  std::vector<std::uint32_t> fill(g.into_begin_.begin(), g.into_begin_.end() - 1);
  for (ArcId a = 0; a < m; ++a) g.into_arcs_[fill[g.arcs_[a].parent]++] = a;

  g.child_begin_.assign(m + 1, 0);
  for (ArcId a = 0; a < m; ++a)
    g.child_begin_[a + 1] =
        g.child_begin_[a] + static_cast<std::uint32_t>(g.arcs_[a].children.size());
  g.child_nodes_.clear();
  for (const HyperArc& arc : g.arcs_)
    g.child_nodes_.insert(g.child_nodes_.end(), arc.children.begin(), arc.children.end());

  g.start_leaves_.clear();
  g.terminals_.clear();
  for (NodeId v = 0; v < n; ++v) {
    const bool start = g.root_ ? v == *g.root_ : g.into_begin_[v] == g.into_begin_[v + 1];
    if (start) g.start_leaves_.push_back(v);
    if (g.nodes_[v].terminal != Terminal::kNone) g.terminals_.push_back(v);
  }
  return std::shared_ptr<const AndOrGraph>(graph_.release());
}

}  // namespace tamp::idan
