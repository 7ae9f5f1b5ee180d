// YAML graph specs: a valid spec loads; each defect is one clear error naming file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "graph_spec_errors.h"
#include "tamp/idan/graph_spec_loader.h"

namespace tamp::idan {
namespace {

using testing::loadError;
using testing::parseError;

constexpr const char* kValid = R"(graph: tiny
root: INIT
nodes:
  - name: held
  - name: done
    terminal: success
  - {name: gave_up, terminal: failure, cost: 4}
augmented_arcs:
  - name: grasp
    parent: held
    cost: 1
    actions:
      - {name: grasp, role: arm, args: [target]}
  - {name: give_up, parent: gave_up, cost: 0}
hyperarcs:
  - name: lift
    children: [held]
    parent: done
    cost: 2
    actions:
      - {name: lift, role: arm}
)";

TEST(GraphSpecLoader, LoadsValidSpec) {
  auto g = parseYamlGraphSpec(kValid, "tiny.yaml");
  EXPECT_EQ(g->name(), "tiny");
  EXPECT_EQ(g->numNodes(), 4u);
  EXPECT_EQ(g->numArcs(), 3u);
  ASSERT_TRUE(g->root());
  EXPECT_EQ(g->node(*g->root()).name, "INIT");
  const HyperArc& grasp = g->arc(*g->findArc("grasp"));
  EXPECT_TRUE(grasp.augmented);
  ASSERT_EQ(grasp.actions.size(), 1u);
  EXPECT_EQ(grasp.actions[0].role, "arm");
  EXPECT_EQ(grasp.actions[0].arguments, std::vector<std::string>{"target"});
  EXPECT_EQ(g->node(*g->findNode("gave_up")).terminal, Terminal::kFailure);
  EXPECT_DOUBLE_EQ(g->node(*g->findNode("gave_up")).cost, 4.0);
}

// Replaces the first occurrence of `from` in the valid spec and returns the error message.
std::string errorAfter(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return parseError(text, "spec.yaml");
}

void expectError(const std::string& message, const std::string& location,
                 const std::string& problem) {
  EXPECT_EQ(message.rfind(location, 0), 0u) << message;
  EXPECT_NE(message.find(problem), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST(GraphSpecLoader, UnknownNode) {
  expectError(errorAfter("children: [held]", "children: [hold]"),
              "spec.yaml:17:", "unknown node 'hold'");
}

TEST(GraphSpecLoader, DuplicateName) {
  expectError(errorAfter("  - name: done\n", "  - name: held\n  - name: done\n"),
              "spec.yaml:5:", "duplicate name 'held'");
}

TEST(GraphSpecLoader, NoSuccessTerminal) {
  expectError(errorAfter("terminal: success", "terminal: failure"),
              "spec.yaml:", "no success terminal");
}

TEST(GraphSpecLoader, Cycle) {
  std::string cyclic =
      std::string(kValid) + "  - {name: back, children: [done], parent: held, cost: 1}\n";
  const std::string m = parseError(cyclic, "spec.yaml");
  EXPECT_NE(m.find("cycle"), std::string::npos) << m;
  // The named line is one of the two arcs of the cycle.
  EXPECT_TRUE(m.rfind("spec.yaml:16:", 0) == 0 || m.rfind("spec.yaml:22:", 0) == 0) << m;
}

TEST(GraphSpecLoader, SuccessUnreachableFromRoot) {
  std::string text = kValid;
  text.replace(text.find("  - name: held\n"), 15, "  - name: held\n  - name: orphan\n");
  text.replace(text.find("children: [held]"), 16, "children: [held, orphan]");
  expectError(parseError(text, "spec.yaml"),
              "spec.yaml:6:", "success node 'done' cannot be reached from the root");
}

TEST(GraphSpecLoader, NegativeCost) {
  expectError(errorAfter("cost: 2", "cost: -2"), "spec.yaml:16:", "cost -2");
}

TEST(GraphSpecLoader, ActionWithoutRole) {
  expectError(errorAfter("{name: lift, role: arm}", "{name: lift}"),
              "spec.yaml:16:", "action 'lift' of hyper-arc 'lift' names no agent role");
}

TEST(GraphSpecLoader, UnknownKeyAndBadTypesAndBadYaml) {
  expectError(errorAfter("cost: 2", "cots: 2"), "spec.yaml:", "unknown key 'cots'");
  expectError(errorAfter("cost: 2", "cost: two"), "spec.yaml:19:", "expected a number");
  expectError(errorAfter("terminal: success", "terminal: maybe"),
              "spec.yaml:6:", "expected success or failure");
  expectError(errorAfter("children: [held]", "children: [held"), "spec.yaml:", "invalid YAML");
}

TEST(GraphSpecLoader, MissingFileNamesIt) {
  EXPECT_EQ(loadError("/nonexistent/g.yaml"),
            "/nonexistent/g.yaml: cannot open the file for reading: no such file");
}

TEST(GraphSpecLoader, OnlyRegularFilesAreRead) {
  // Would read until memory runs out: refused before the first byte, as a bad file.
  EXPECT_EQ(loadError("/dev/zero"),
            "/dev/zero: is not a regular file (a device, FIFO or socket), expected a regular file");
  const std::string dir = ::testing::TempDir() + "/spec_dir.yaml";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(loadError(dir), dir + ": is a directory, expected a regular file");
}

TEST(GraphSpecLoader, DuplicateKeysAndListKeysAreErrors) {
  expectError(errorAfter("  - name: held\n", "  - name: held\n    name: other\n"),
              "spec.yaml:5:", "duplicate key 'name' (first given on line 4)");
  expectError(errorAfter("graph: tiny\n", "graph: tiny\ngraph: huge\n"),
              "spec.yaml:2:", "duplicate key 'graph'");
  expectError(errorAfter("graph: tiny\n", "graph: tiny\n? [a, b]\n: 1\n"),
              "spec.yaml:2:", "expected a key name but found a list or a mapping");
}

TEST(GraphSpecLoader, ASecondDocumentIsAnError) {
  const std::string text = std::string(kValid) + "---\ngraph: other\n";
  expectError(parseError(text, "two.yaml"),
              "two.yaml:22:", "a second YAML document, expected one graph per file");
}

TEST(GraphSpecLoader, UpperCaseExtensionBomAndCrLineEndsLoadAsYaml) {
  const std::string dir = ::testing::TempDir();
  std::string cr = kValid;
  for (char& c : cr)
    if (c == '\n') c = '\r';
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"/upper.YAML", kValid},
           {"/bom.yml", "\xEF\xBB\xBF" + std::string(kValid)},
           {"/cr_only.yaml", cr}}) {
    std::ofstream(dir + name, std::ios::binary) << text;
    const auto g = loadGraphSpec(dir + name);
    EXPECT_EQ(g->name(), "tiny") << name;
    EXPECT_EQ(g->numNodes(), 4u) << name;
  }
  // Line numbers count CR-only line ends too.
  std::string bad = cr;
  bad.replace(bad.find("children: [held]"), 16, "children: [hold]");
  std::ofstream(dir + "/cr_bad.yaml", std::ios::binary) << bad;
  expectError(loadError(dir + "/cr_bad.yaml"), dir + "/cr_bad.yaml:17:", "unknown node 'hold'");
}

TEST(GraphSpecLoader, SuccessOnlyThroughAFailureNodeIsAnError) {
  // done needs gave_up, a failure node: the graph ends there before done can be reached.
  expectError(errorAfter("children: [held]", "children: [gave_up]"), "spec.yaml:",
              "success node 'done' can be reached from the root 'INIT' only through a failure "
              "node, which ends the graph");
  // With a second way in that avoids the failure node, the spec is valid.
  std::string ok = kValid;
  ok += "  - {name: lift_anyway, children: [gave_up], parent: done, cost: 1}\n";
  EXPECT_NO_THROW(parseYamlGraphSpec(ok, "ok.yaml"));
}

TEST(GraphSpecLoader, FiniteCostsThatSumToInfinityAreAnError) {
  // grasp (1e308) then lift (1e308): each cost is finite, their sum is not.
  std::string text = kValid;
  text.replace(text.find("    cost: 1\n"), 11, "    cost: 1.0e308\n");
  text.replace(text.find("    cost: 2\n"), 11, "    cost: 1.0e308\n");
  expectError(parseError(text, "huge.yaml"),
              "huge.yaml:", "the costs on the cheapest way to terminal 'done' sum to infinity");
}

TEST(GraphSpecLoader, AnEmptyLegacyFileAndADirectoryAreSaidToBeSo) {
  const std::string empty = ::testing::TempDir() + "/empty_legacy.txt";
  std::ofstream{empty};
  EXPECT_EQ(loadError(empty),
            empty + ":1: the file is empty, expected the header 'graph_name node_count head_node'");
  const std::string dir = ::testing::TempDir() + "/legacy_dir.txt";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(loadError(dir), dir + ": is a directory, expected a regular file");
}

// Inputs the fuzzer (scripts/fuzz.sh) found to crash or hang a reader; each must now end in a
// one-line error. yaml_loadall_never_ends.yaml: YAML::LoadAll returned empty documents forever.
TEST(GraphSpecLoader, FuzzerFindingsEndInAnError) {
  for (const char* file : {"yaml_loadall_never_ends.yaml"}) {
    const std::string path = TAMP_TEST_DATA_DIR "/fuzz_regressions/" + std::string(file);
    const std::string m = loadError(path);
    EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(GraphSpecLoader, AnEmptyFileIsReportedOnLineOne) {
  const std::string empty = ::testing::TempDir() + "/empty.graph.yaml";
  std::ofstream(empty) << "# nothing but a comment\n";
  expectError(loadError(empty), empty + ":1:", "holds no YAML document");
  expectError(loadError(::testing::TempDir() + "/empty.graph.yaml"), empty + ":1:", "no YAML");
}

}  // namespace
}  // namespace tamp::idan
