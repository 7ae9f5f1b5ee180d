// YAML graph specs (format in graph_spec_loader.h and docs/graph_spec.md).
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <sstream>
#include <unordered_map>

#include "tamp/common/text_file.h"
#include "tamp/idan/graph_spec_loader.h"

namespace tamp::idan {
namespace {

// Counts the documents of a YAML stream and where the second one starts. YAML::LoadAll is not
// used: on some malformed input it keeps returning empty documents and never ends, while each
// HandleNextDocument call returns; so the stream is walked document by document, at most two.
class DocumentCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  int documents() const { return documents_; }
  const YAML::Mark& second() const { return second_; }

 private:
  int documents_ = 0;
  YAML::Mark second_;
};

// yaml-cpp marks a node it made up (a missing value) with line -1: report line 1 then.
int lineOf(const YAML::Node& node) {
  return std::max(node.Mark().line + 1, 1);
}

class YamlSpecReader {
 public:
  explicit YamlSpecReader(std::string source) : source_(std::move(source)) {}

  std::shared_ptr<const AndOrGraph> read(const YAML::Node& doc) {
    if (!doc.IsMap()) fail(doc, "expected a mapping with keys graph, root, nodes, hyperarcs");
    checkKeys(doc, {"graph", "root", "nodes", "augmented_arcs", "hyperarcs"});
    AndOrGraphBuilder builder(scalar(doc, "graph", "a graph name"));
    if (doc["root"]) {
      const YAML::Node root = doc["root"];
      line_of_node_.push_back(lineOf(root));
      builder.addRoot(asString(root, "the root node's name"));
    }
    const YAML::Node nodes = required(doc, "nodes");
    if (!nodes.IsSequence()) fail(nodes, "expected 'nodes' to be a list");
    for (const YAML::Node& n : nodes) readNode(builder, n);

    if (const YAML::Node arcs = doc["augmented_arcs"]) {
      if (!doc["root"]) fail(arcs, "augmented_arcs need a 'root'");
      if (!arcs.IsSequence()) fail(arcs, "expected 'augmented_arcs' to be a list");
      for (const YAML::Node& a : arcs) readArc(builder, a, /*augmented=*/true);
    }
    const YAML::Node arcs = required(doc, "hyperarcs");
    if (!arcs.IsSequence()) fail(arcs, "expected 'hyperarcs' to be a list");
    for (const YAML::Node& a : arcs) readArc(builder, a, /*augmented=*/false);

    if (auto defect = builder.findSpecDefect()) {
      int line = 1;
      if (defect->arc)
        line = line_of_arc_[*defect->arc];
      else if (defect->node)
        line = line_of_node_[*defect->node];
      else
        line = lineOf(doc);
      throw GraphSpecError(source_, line, defect->message);
    }
    return builder.build();
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& problem) const {
    throw GraphSpecError(source_, lineOf(at), problem);
  }

  // yaml-cpp keeps every entry of a mapping, so a repeated key (where one of the two values
  // would silently win) and a key that is itself a list or a mapping are both caught here.
  void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed) const {
    std::unordered_map<std::string, int> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, "expected a key name but found a list or a mapping");
      const std::string key = kv.first.Scalar();
      if (const auto [it, fresh] = seen.emplace(key, lineOf(kv.first)); !fresh)
        fail(kv.first, "duplicate key '" + key + "' (first given on line " +
                           std::to_string(it->second) + ")");
      bool known = false;
      std::string expected;
      for (const char* a : allowed) {
        known = known || key == a;
        expected += std::string(expected.empty() ? "" : ", ") + a;
      }
      if (!known) fail(kv.first, "unknown key '" + key + "', expected one of " + expected);
    }
  }

  YAML::Node required(const YAML::Node& map, const char* key) const {
    YAML::Node value = map[key];
    if (!value) fail(map, std::string("missing '") + key + "'");
    return value;
  }

  std::string asString(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, "expected " + what);
    return node.Scalar();
  }

  std::string scalar(const YAML::Node& map, const char* key, const std::string& what) const {
    return asString(required(map, key), what + " for '" + key + "'");
  }

  double number(const YAML::Node& node, const std::string& what) const {
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, "expected a number for " + what);
    }
  }

  NodeId nodeRef(const AndOrGraphBuilder& builder, const YAML::Node& name,
                 const std::string& arc) const {
    const std::string n = asString(name, "a node name");
    auto id = builder.findNode(n);
    if (!id) fail(name, "unknown node '" + n + "' in hyper-arc '" + arc + "'");
    return *id;
  }

  void readNode(AndOrGraphBuilder& builder, const YAML::Node& n) {
    if (!n.IsMap()) fail(n, "expected a node {name, terminal, cost}");
    checkKeys(n, {"name", "terminal", "cost"});
    const std::string name = scalar(n, "name", "a node name");
    Terminal terminal = Terminal::kNone;
    if (const YAML::Node t = n["terminal"]) {
      const std::string label = asString(t, "success or failure");
      if (label == "success")
        terminal = Terminal::kSuccess;
      else if (label == "failure")
        terminal = Terminal::kFailure;
      else
        fail(t, "terminal is '" + label + "', expected success or failure");
    }
    const double cost = n["cost"] ? number(n["cost"], "the cost of node '" + name + "'") : 0.0;
    line_of_node_.push_back(lineOf(n));
    builder.addNode(name, terminal, cost);
  }

  std::vector<Action> readActions(const YAML::Node& arc, const std::string& arc_name) const {
    std::vector<Action> actions;
    const YAML::Node list = arc["actions"];
    if (!list) return actions;
    if (!list.IsSequence()) fail(list, "expected 'actions' of '" + arc_name + "' to be a list");
    for (const YAML::Node& a : list) {
      if (!a.IsMap()) fail(a, "expected an action {name, role, args}");
      checkKeys(a, {"name", "role", "args"});
      Action action;
      action.name = scalar(a, "name", "an action name");
      if (const YAML::Node role = a["role"]) action.role = asString(role, "an agent role");
      if (const YAML::Node args = a["args"]) {
        if (!args.IsSequence()) fail(args, "expected 'args' to be a list");
        for (const YAML::Node& arg : args) action.arguments.push_back(asString(arg, "an argument"));
      }
      actions.push_back(std::move(action));
    }
    return actions;
  }

  void readArc(AndOrGraphBuilder& builder, const YAML::Node& a, bool augmented) {
    if (!a.IsMap()) fail(a, "expected a hyper-arc {name, children, parent, cost, actions}");
    if (augmented)
      checkKeys(a, {"name", "parent", "cost", "actions"});
    else
      checkKeys(a, {"name", "children", "parent", "cost", "actions"});
    const std::string name = scalar(a, "name", "a hyper-arc name");
    const NodeId parent = nodeRef(builder, required(a, "parent"), name);
    const double cost = number(required(a, "cost"), "the cost of hyper-arc '" + name + "'");
    std::vector<Action> actions = readActions(a, name);
    line_of_arc_.push_back(lineOf(a));
    if (augmented) {
      builder.addAugmentedArc(name, parent, cost, std::move(actions));
      return;
    }
    const YAML::Node children = required(a, "children");
    if (!children.IsSequence() || children.size() == 0)
      fail(children, "expected 'children' of '" + name + "' to be a non-empty list");
    std::vector<NodeId> ids;
    for (const YAML::Node& c : children) ids.push_back(nodeRef(builder, c, name));
    builder.addArc(name, std::move(ids), parent, cost, std::move(actions));
  }

  std::string source_;
  std::vector<int> line_of_node_;
  std::vector<int> line_of_arc_;
};

}  // namespace

std::shared_ptr<const AndOrGraph> parseYamlGraphSpec(const std::string& text,
                                                     const std::string& source) {
  YAML::Node doc;
  DocumentCounter counter;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (counter.documents() < 2 && parser.HandleNextDocument(counter)) {
    }
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw GraphSpecError(source, std::max(e.mark.line + 1, 1), "invalid YAML: " + e.msg);
  }
  if (counter.documents() > 1)
    throw GraphSpecError(source, std::max(counter.second().line + 1, 1),
                         "a second YAML document, expected one graph per file");
  if (counter.documents() == 0 || doc.IsNull())
    throw GraphSpecError(source, 1,
                         "the file holds no YAML document, expected a mapping with keys graph, "
                         "root, nodes, hyperarcs");
  try {
    return YamlSpecReader(source).read(doc);
  } catch (const YAML::Exception& e) {
    // A value of a kind the reader did not check for; still bad input, not a bug.
    throw GraphSpecError(source, std::max(e.mark.line + 1, 1), "invalid spec: " + e.msg);
  }
}

std::shared_ptr<const AndOrGraph> loadYamlGraphSpec(const std::filesystem::path& path) {
  try {
    return parseYamlGraphSpec(common::readTextFile(path), path.string());
  } catch (const common::FileReadError& e) {
    throw GraphSpecError(path.string(), 0, e.problem());
  }
}

std::shared_ptr<const AndOrGraph> loadGraphSpec(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") return loadYamlGraphSpec(path);
  return importLegacyGraph(path);
}

}  // namespace tamp::idan
