#include "tamp/idan/dot_export.h"

#include <sstream>
#include <string>
#include <vector>

namespace tamp::idan {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string arcLabel(const HyperArc& arc) {
  std::string label = arc.name;
  for (const Action& a : arc.actions) label += "\\n" + a.name + " [" + a.role + "]";
  return label;
}

// What is drawn of one graph instance: which nodes hold and which arcs ran.
struct InstanceView {
  std::size_t index;
  std::string root_label;
  std::vector<char> achieved;
  std::vector<char> executed;
  std::string caption;
};

void writeCluster(std::ostream& out, const AndOrGraph& g, const InstanceView& view,
                  const std::string& prefix, bool as_cluster) {
  if (as_cluster) {
    out << "  subgraph cluster_" << prefix << " {\n    label=" << quoted(view.caption)
        << ";\n    style=rounded; color=gray60;\n";
  }
  for (NodeId v = 0; v < g.numNodes(); ++v) {
    const Node& n = g.node(v);
    const bool is_root = g.root() && *g.root() == v;
    std::string attrs = "label=" + quoted(is_root ? view.root_label : n.name);
    if (n.terminal == Terminal::kSuccess)
      attrs += ", shape=doublecircle, color=darkgreen";
    else if (n.terminal == Terminal::kFailure)
      attrs += ", shape=doubleoctagon, color=firebrick";
    else if (is_root)
      attrs += ", shape=box, color=darkgreen";
    else
      attrs += ", shape=ellipse";
    if (view.achieved[v]) attrs += ", style=filled, fillcolor=lightblue";
    out << "    " << prefix << "_n" << v << " [" << attrs << "];\n";
  }
  for (ArcId a = 0; a < g.numArcs(); ++a) {
    const HyperArc& arc = g.arc(a);
    const std::string point = prefix + "_a" + std::to_string(a);
    const std::string style = view.executed[a] ? ", color=blue, penwidth=2.5" : "";
    out << "    " << point << " [shape=point, width=0.08, xlabel=" << quoted(arcLabel(arc))
        << ", fontsize=8" << style << "];\n";
    for (NodeId c : g.childrenOf(a))
      out << "    " << prefix << "_n" << c << " -> " << point << " [arrowhead=none" << style
          << "];\n";
    out << "    " << point << " -> " << prefix << "_n" << arc.parent << " [label="
        << quoted(std::to_string(arc.cost).substr(0, std::to_string(arc.cost).find('.') + 2))
        << ", fontsize=8" << style << "];\n";
  }
  if (as_cluster) out << "  }\n";
}

// Built with a stream: GCC 12's -Wrestrict misfires on `"literal" + std::to_string(...)`.
std::string caption(std::size_t index, ConfigurationId configuration, std::string_view state) {
  std::ostringstream text;
  text << 'G' << index << " (configuration " << configuration << ", " << state << ')';
  return text.str();
}

std::string dotNodeId(std::size_t graph_index, NodeId node) {
  std::ostringstream id;
  id << 'g' << graph_index << "_n" << node;
  return id.str();
}

InstanceView viewOf(const AugmentedGraph& instance) {
  const AndOrGraph& g = instance.graph();
  InstanceView view{instance.index(), instance.rootLabel(), std::vector<char>(g.numNodes(), 0),
                    std::vector<char>(g.numArcs(), 0), ""};
  for (NodeId v = 0; v < g.numNodes(); ++v) view.achieved[v] = instance.isAchieved(v);
  for (ArcId a : instance.executedArcs()) view.executed[a] = 1;
  view.caption = caption(instance.index(), instance.configuration(), "live");
  return view;
}

InstanceView viewOf(const GraphNetwork& network, std::size_t index, const GraphSummary& s) {
  const AndOrGraph& g = network.graph();
  const std::string root = g.root() ? g.node(*g.root()).name : std::string();
  InstanceView view{index, root + '#' + std::to_string(index), std::vector<char>(g.numNodes(), 0),
                    std::vector<char>(g.numArcs(), 0), ""};
  for (NodeId leaf : g.startLeaves()) view.achieved[leaf] = 1;
  for (ArcId a : network.executedArcs(s)) {
    view.executed[a] = 1;
    view.achieved[g.arc(a).parent] = 1;
  }
  view.caption = caption(index, s.configuration, toString(s.outcome));
  return view;
}

}  // namespace

void writeDot(std::ostream& out, const AndOrGraph& graph) {
  InstanceView view{0, graph.root() ? graph.node(*graph.root()).name : "",
                    std::vector<char>(graph.numNodes(), 0), std::vector<char>(graph.numArcs(), 0),
                    graph.name()};
  out << "digraph " << quoted(graph.name()) << " {\n  rankdir=BT;\n";
  writeCluster(out, graph, view, "g", false);
  out << "}\n";
}

void writeDot(std::ostream& out, const AugmentedGraph& instance) {
  out << "digraph " << quoted(instance.graph().name()) << " {\n  rankdir=BT;\n";
  writeCluster(out, instance.graph(), viewOf(instance), "g", false);
  out << "}\n";
}

void writeNetworkDot(std::ostream& out, const GraphNetwork& network,
                     const NetworkDotOptions& options) {
  const AndOrGraph& g = network.graph();
  const auto finished = network.finishedGraphs();
  const bool live = network.status() == NetworkStatus::kRunning;
  const std::size_t total = finished.size() + (live ? 1 : 0);
  const std::size_t keep = std::max<std::size_t>(options.max_graphs, 2);
  auto drawn = [&](std::size_t i) {
    return total <= keep || i < keep / 2 || i >= total - keep / 2;
  };

  out << "digraph network {\n  rankdir=LR; compound=true; newrank=true;\n  label="
      << quoted("AND/OR graph network '" + g.name() + "', depth " +
                std::to_string(network.depth()) + ", " + std::string(toString(network.status())))
      << ";\n";
  std::vector<std::string> anchors(total);  // the node each transition leaves from / enters
  for (std::size_t i = 0; i < total; ++i) {
    if (!drawn(i)) continue;
    std::string prefix = "g";
    prefix += std::to_string(i);
    const InstanceView view =
        i < finished.size() ? viewOf(network, i, finished[i]) : viewOf(network.current());
    writeCluster(out, g, view, prefix, true);
    anchors[i] = dotNodeId(i, g.root() ? *g.root() : g.startLeaves()[0]);
  }
  for (std::size_t i = 0; i + 1 < total; ++i) {
    if (!drawn(i) || !drawn(i + 1)) {
      if (drawn(i) && !drawn(i + 1)) {
        out << "  elided [shape=plaintext, label="
            << quoted("... " + std::to_string(total - keep) + " graphs elided ...") << "];\n";
        out << "  " << anchors[i] << " -> elided [style=dashed];\n";
      } else if (!drawn(i) && drawn(i + 1)) {
        out << "  elided -> " << anchors[i + 1] << " [style=dashed];\n";
      }
      continue;
    }
    const GraphSummary& s = finished[i];
    const auto executed = network.executedArcs(s);
    const std::string from =
        executed.empty() ? anchors[i] : dotNodeId(i, g.arc(executed.back()).parent);
    out << "  " << from << " -> " << anchors[i + 1]
        << " [style=dashed, color=gray40, label=" << quoted(std::string(toString(s.outcome)))
        << "];\n";
  }
  out << "}\n";
}

}  // namespace tamp::idan
