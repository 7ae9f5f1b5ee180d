// Import of the plain-text AND/OR graph format of the group's earlier software (DESIGN.md).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

#include "tamp/common/text_file.h"
#include "tamp/idan/augmented_graph.h"
#include "tamp/idan/graph_net_search.h"
#include "tamp/idan/graph_spec_loader.h"

namespace tamp::idan {
namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '\n') ++line;
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    tokens.push_back({text.substr(start, i - start), line});
  }
  return tokens;
}

// Lower graphs nest by recursion (each import reads the files it names); a bound keeps a long
// chain of files from overflowing the stack. Real hierarchies are a few levels deep.
constexpr std::size_t kMaxLowerGraphDepth = 32;

// The import in progress on this thread: the files open from the top-level file down (to
// report a lower graph that names itself), and the cost of each lower graph already imported,
// so that a file named by many hyper-arcs is read once per top-level import.
struct ImportState {
  std::vector<std::string> stack;
  std::map<std::string, double> cost_of;
};
thread_local ImportState g_import;

std::shared_ptr<const AndOrGraph> importFile(const std::filesystem::path& path);

class LegacyReader {
 public:
  LegacyReader(std::vector<Token> tokens, std::string source, std::filesystem::path folder)
      : tokens_(std::move(tokens)), source_(std::move(source)), folder_(std::move(folder)) {}

  std::shared_ptr<const AndOrGraph> read() {
    if (tokens_.empty())
      throw GraphSpecError(source_, 1,
                           "the file is empty, expected the header 'graph_name node_count "
                           "head_node'");
    const Token& name = next("the graph name (header: graph_name node_count head_node)");
    const long count = integer(next("the node count (header)"), "a node count");
    const Token& head = next("the head node (header)");

    std::vector<std::string> names;
    std::vector<double> costs;
    std::vector<int> node_lines;
    for (long k = 0; k < count; ++k) {
      const Token& n = next("node record " + std::to_string(k + 1) + " of " +
                            std::to_string(count) + " ('node_name cost')");
      const double cost =
          number(next("the cost of node '" + n.text + "'"),
                 "the cost of node '" + n.text + "' (is the header's node count right?)");
      names.push_back(n.text);
      costs.push_back(cost);
      node_lines.push_back(n.line);
    }

    AndOrGraphBuilder builder(name.text);
    bool head_found = false;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const bool is_head = names[k] == head.text;
      head_found = head_found || is_head;
      builder.addNode(names[k], is_head ? Terminal::kSuccess : Terminal::kNone, costs[k]);
    }
    if (!head_found)
      throw GraphSpecError(source_, head.line,
                           "head node '" + head.text + "' is not among the " +
                               std::to_string(count) + " node records");

    std::vector<int> arc_lines;
    while (pos_ < tokens_.size()) {
      readArc(builder, arc_lines, count);
    }

    if (auto defect = builder.findSpecDefect()) {
      int line = head.line;
      if (defect->arc)
        line = arc_lines[*defect->arc];
      else if (defect->node)
        line = node_lines[*defect->node];
      throw GraphSpecError(source_, line, defect->message);
    }
    return builder.build();
  }

 private:
  // `node_count` is the header's: a wrong one shifts every record, which shows first as a bad
  // child count in the first hyper-arc record.
  void readArc(AndOrGraphBuilder& builder, std::vector<int>& arc_lines, long node_count) {
    const Token& arc = next("a hyper-arc name");
    const std::string record = "hyper-arc '" + arc.text + "'";
    const std::string hint = arc_lines.empty() ? " (first hyper-arc record: is the header's node "
                                                 "count, " +
                                                     std::to_string(node_count) + ", right?)"
                                               : "";
    const long child_count =
        integer(next("the child count of " + record), "the child count of " + record + hint);
    if (child_count < 1)
      throw GraphSpecError(
          source_, arc.line,
          record + " has " + std::to_string(child_count) + " children, expected at least 1" + hint);
    const NodeId parent = nodeRef(builder, next("the parent of " + record), record);
    double cost = number(next("the cost of " + record), "the cost of " + record);
    const Token& lower = next("the lower-graph field of " + record + " ('-' or a file)");
    if (lower.text != "-") cost = lowerGraphCost(lower);
    std::vector<NodeId> children;
    for (long c = 0; c < child_count; ++c)
      children.push_back(nodeRef(builder,
                                 next("child " + std::to_string(c + 1) + " of " +
                                      std::to_string(child_count) + " of " + record),
                                 record));
    arc_lines.push_back(arc.line);
    builder.addArc(arc.text, std::move(children), parent, cost);
  }

  const Token& next(const std::string& expected) {
    if (pos_ >= tokens_.size()) {
      const int line = tokens_.empty() ? 1 : tokens_.back().line;
      throw GraphSpecError(source_, line,
                           "truncated record: end of file where " + expected + " was expected");
    }
    return tokens_[pos_++];
  }

  long integer(const Token& t, const std::string& what) const {
    long value = 0;
    auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || end != t.text.data() + t.text.size())
      throw GraphSpecError(source_, t.line, "'" + t.text + "' is not an integer, expected " + what);
    return value;
  }

  double number(const Token& t, const std::string& what) const {
    try {
      std::size_t used = 0;
      const double value = std::stod(t.text, &used);
      if (used == t.text.size()) return value;
    } catch (const std::exception&) {
    }
    throw GraphSpecError(source_, t.line, "'" + t.text + "' is not a number, expected " + what);
  }

  NodeId nodeRef(const AndOrGraphBuilder& builder, const Token& t, const std::string& record) {
    auto id = builder.findNode(t.text);
    if (!id) throw GraphSpecError(source_, t.line, "unknown node '" + t.text + "' in " + record);
    return *id;
  }

  /// The lower graph's file, which must lie in this file's folder (or below it): a spec may not
  /// make the importer read, or echo in an error, a file elsewhere on the machine.
  std::filesystem::path lowerGraphPath(const Token& t) const {
    namespace fs = std::filesystem;
    const fs::path name(t.text);
    if (name.is_absolute())
      throw GraphSpecError(source_, t.line,
                           "lower graph '" + t.text +
                               "' is an absolute path, expected a file in the folder of " +
                               source_);
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(folder_.empty() ? fs::path(".") : folder_, ec);
    const fs::path full = fs::weakly_canonical(base / name, ec);
    const auto [b, f] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
    if (ec || b != base.end() || f == full.end())
      throw GraphSpecError(source_, t.line,
                           "lower graph '" + t.text + "' is outside the folder of " + source_ +
                               ", expected a file in that folder");
    return full;
  }

  double lowerGraphCost(const Token& t) {
    const std::string path = lowerGraphPath(t).string();
    if (std::find(g_import.stack.begin(), g_import.stack.end(), path) != g_import.stack.end())
      throw GraphSpecError(source_, t.line,
                           "lower graph '" + t.text + "' includes itself (cyclic lower graphs)");
    if (const auto known = g_import.cost_of.find(path); known != g_import.cost_of.end())
      return known->second;
    if (g_import.stack.size() >= kMaxLowerGraphDepth)
      throw GraphSpecError(source_, t.line,
                           "lower graph '" + t.text + "' nests lower graphs more than " +
                               std::to_string(kMaxLowerGraphDepth) + " files deep");
    std::shared_ptr<const AndOrGraph> lower;
    try {
      lower = importFile(path);
    } catch (const GraphSpecError& e) {
      throw GraphSpecError(source_, t.line, "in lower graph '" + t.text + "': " + e.what());
    }
    const double cost = cheapestSolutionCost(*lower);
    if (std::isinf(cost))
      throw GraphSpecError(source_, t.line, "lower graph '" + t.text + "' has no solution");
    g_import.cost_of.emplace(path, cost);
    return cost;
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string source_;
  std::filesystem::path folder_;
};

}  // namespace

double cheapestSolutionCost(const AndOrGraph& graph) {
  // AugmentedGraph needs shared ownership; a non-owning alias is enough for this local use.
  std::shared_ptr<const AndOrGraph> alias(std::shared_ptr<const AndOrGraph>(), &graph);
  AugmentedGraph fresh(alias, 0, 0);
  GraphNetSearch search(graph);
  search.propagate(fresh);
  return search.remainingCost();
}

std::shared_ptr<const AndOrGraph> parseLegacyGraph(const std::string& text,
                                                   const std::string& source,
                                                   const std::filesystem::path& folder) {
  // A fresh top-level import: costs remembered from an earlier one may be stale.
  if (g_import.stack.empty()) g_import.cost_of.clear();
  return LegacyReader(tokenize(text), source, folder).read();
}

namespace {

std::shared_ptr<const AndOrGraph> importFile(const std::filesystem::path& path) {
  std::string text;
  try {
    text = common::readTextFile(path);
  } catch (const common::FileReadError& e) {
    throw GraphSpecError(path.string(), 0, e.problem());
  }
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  g_import.stack.push_back(ec ? path.lexically_normal().string() : canonical.string());
  try {
    auto graph = parseLegacyGraph(text, path.string(), path.parent_path());
    g_import.stack.pop_back();
    return graph;
  } catch (...) {
    g_import.stack.pop_back();
    throw;
  }
}

}  // namespace

std::shared_ptr<const AndOrGraph> importLegacyGraph(const std::filesystem::path& path) {
  // A fresh top-level import: costs remembered from an earlier one may be stale.
  if (g_import.stack.empty()) g_import.cost_of.clear();
  return importFile(path);
}

}  // namespace tamp::idan
