#pragma once
// An AND/OR graph (paper section 4, Definition "vanilla AND/OR graph" and its augmentation).
//
// A node is a symbolic state; a hyper-arc maps a set of child nodes (prerequisites, all needed:
// AND) to one parent node (the result) and carries a cost and an ordered list of actions, each
// naming the agent role that performs it. Several hyper-arcs into one parent are alternatives
// (OR). Terminal nodes are labelled success or failure. The optional root is the augmented node
// (`INIT`), instantiated as `INIT#i` for graph i of a network; its augmented hyper-arcs map the
// current configuration into the graph. The start leaves hold at the start of every graph
// instance: the root alone when there is one, else every node no hyper-arc leads into (graphs
// imported from the legacy format).
//
// The graph is immutable once built and is shared by every AugmentedGraph of a network, so a
// network of any depth stores its structure once. Build it with AndOrGraphBuilder.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tamp/idan/ids.h"

namespace tamp::idan {

enum class Terminal : std::uint8_t { kNone, kSuccess, kFailure };

/// "success", "failure" or "none".
std::string_view toString(Terminal terminal);

/// One step of a hyper-arc, performed by the agent playing `role` (e.g. "arm", "left_arm",
/// "base"). `arguments` are symbolic (e.g. "target", "closest_to_target"); the TMP interface of a
/// domain grounds them with the knowledge base.
struct Action {
  std::string name;
  std::string role;
  std::vector<std::string> arguments;
};

struct Node {
  std::string name;
  Terminal terminal = Terminal::kNone;
  /// Added to every solution that reaches the node; on a failure terminal it stands for the
  /// expected cost of continuing in a further graph, which makes success the cheaper choice.
  double cost = 0.0;
};

struct HyperArc {
  std::string name;
  std::vector<NodeId> children;
  NodeId parent = 0;
  double cost = 0.0;
  std::vector<Action> actions;
  /// True for the root's augmented hyper-arcs (children = {root}).
  bool augmented = false;
};

class AndOrGraph {
 public:
  const std::string& name() const { return name_; }
  std::size_t numNodes() const { return nodes_.size(); }
  std::size_t numArcs() const { return arcs_.size(); }
  const Node& node(NodeId id) const { return nodes_[id]; }
  const HyperArc& arc(ArcId id) const { return arcs_[id]; }
  std::optional<NodeId> findNode(std::string_view name) const;
  std::optional<ArcId> findArc(std::string_view name) const;
  /// The augmented node, when the graph has one (graphs imported from the legacy format do not).
  std::optional<NodeId> root() const { return root_; }

  /// Hyper-arcs whose parent is `node`: the OR alternatives for reaching it.
  std::span<const ArcId> arcsInto(NodeId node) const;
  /// Children of `arc`, from a flat array (the search reads these, not HyperArc::children).
  std::span<const NodeId> childrenOf(ArcId arc) const;
  /// All nodes, every child before the parents it leads to.
  std::span<const NodeId> topologicalOrder() const { return topological_order_; }
  /// What holds at the start of each graph instance: the root, or (without a root) every node
  /// no hyper-arc leads into. Every other node must be reached through hyper-arcs.
  std::span<const NodeId> startLeaves() const { return start_leaves_; }
  std::span<const NodeId> terminals() const { return terminals_; }

 private:
  friend class AndOrGraphBuilder;
  AndOrGraph() = default;

  std::string name_;
  std::vector<Node> nodes_;
  std::vector<HyperArc> arcs_;
  std::optional<NodeId> root_;
  std::unordered_map<std::string, NodeId> node_index_;
  std::unordered_map<std::string, ArcId> arc_index_;
  // Compressed adjacency: arcs into node n are into_arcs_[into_begin_[n] .. into_begin_[n+1]).
  std::vector<std::uint32_t> into_begin_;
  std::vector<ArcId> into_arcs_;
  std::vector<std::uint32_t> child_begin_;
  std::vector<NodeId> child_nodes_;
  std::vector<NodeId> topological_order_;
  std::vector<NodeId> start_leaves_;
  std::vector<NodeId> terminals_;
};

/// What is wrong with a graph under construction, pointing at the node or arc at fault so a
/// loader can name the line it came from.
struct GraphDefect {
  enum class Kind {
    kNoSuccessTerminal,
    kCycle,
    kSuccessUnreachable,
    kSuccessOnlyThroughFailure,  ///< every derivation of the success node passes a failure node
    kCostOverflow,               ///< finite costs whose cheapest solution sums to infinity
    kNegativeCost,
    kMissingRole,
    kDuplicateName,
    kBadRoot
  };
  Kind kind;
  std::optional<NodeId> node;
  std::optional<ArcId> arc;
  std::string message;
};

/// Thrown by AndOrGraphBuilder::build() (and by loaders, with file and line) on a defect.
class GraphError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AndOrGraphBuilder {
 public:
  explicit AndOrGraphBuilder(std::string name);

  /// Adds a node; a repeated name is reported by findDefect().
  NodeId addNode(std::string name, Terminal terminal = Terminal::kNone, double cost = 0.0);
  /// Adds the augmented root node (at most one).
  NodeId addRoot(std::string name);
  ArcId addArc(std::string name, std::vector<NodeId> children, NodeId parent, double cost,
               std::vector<Action> actions = {});
  /// Adds an augmented hyper-arc root -> parent. Requires addRoot() first.
  ArcId addAugmentedArc(std::string name, NodeId parent, double cost,
                        std::vector<Action> actions = {});

  std::size_t numNodes() const { return graph_->nodes_.size(); }
  std::optional<NodeId> findNode(std::string_view name) const;

  /// The first defect found (duplicate name, negative cost, action without role, cycle, no
  /// success terminal, success terminal unreachable from the start leaves), or none.
  std::optional<GraphDefect> findDefect() const { return findDefect(false); }
  /// findDefect() plus what a spec file a person wrote must not hold either: a success terminal
  /// reachable only through a failure node (which ends the graph first), or costs whose cheapest
  /// solution sums to infinity. The loaders (graph_spec_loader.h) use this one.
  std::optional<GraphDefect> findSpecDefect() const { return findDefect(true); }
  /// Validates and freezes the graph. Throws GraphError naming the defect.
  std::shared_ptr<const AndOrGraph> build();

 private:
  std::optional<GraphDefect> findDefect(bool spec) const;
  std::optional<GraphDefect> findLocalDefect() const;
  std::optional<GraphDefect> computeOrder(std::vector<NodeId>& order) const;
  std::unique_ptr<AndOrGraph> graph_;
  struct Duplicate {
    std::string name;
    std::optional<NodeId> node;
    std::optional<ArcId> arc;
  };
  std::vector<Duplicate> duplicates_;
};

}  // namespace tamp::idan
