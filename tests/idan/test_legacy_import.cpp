// Import of the earlier software's plain-text graphs, lower graphs, and its error cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "graph_spec_errors.h"
#include "tamp/idan/graph_spec_loader.h"

namespace tamp::idan {
namespace {

const std::string kData = TAMP_TEST_DATA_DIR "/legacy";

TEST(LegacyImport, ReadsNodesArcsHeadAndLowerGraph) {
  auto g = loadGraphSpec(kData + "/assembly.txt");
  EXPECT_EQ(g->name(), "assembly");
  EXPECT_EQ(g->numNodes(), 4u);
  EXPECT_EQ(g->numArcs(), 3u);
  EXPECT_FALSE(g->root());
  EXPECT_EQ(g->node(*g->findNode("done")).terminal, Terminal::kSuccess);
  EXPECT_DOUBLE_EQ(g->node(*g->findNode("joined")).cost, 1.0);
  const HyperArc& join = g->arc(*g->findArc("join"));
  EXPECT_EQ(join.children.size(), 2u) << "two children make an AND arc";
  auto leaves = g->startLeaves();
  EXPECT_EQ(std::vector<NodeId>(leaves.begin(), leaves.end()),
            (std::vector<NodeId>{*g->findNode("partA"), *g->findNode("partB")}));
  // tool.txt: shape (2) + shaped (1) + polish (1) = 4 replaces the record's 9.
  EXPECT_DOUBLE_EQ(g->arc(*g->findArc("finish_with_tool")).cost, 4.0);
  // join 3 + joined 1 + finish 2 = 6 beats finish_with_tool 4 + joined 4 = 8.
  EXPECT_DOUBLE_EQ(cheapestSolutionCost(*g), 6.0);
}

std::string importError(const std::string& text) {
  try {
    parseLegacyGraph(text, "g.txt", kData);
  } catch (const GraphSpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(LegacyImport, WrongNodeCountIsReported) {
  const std::string m = importError("g 3 a\na 0\nb 0\nx 0\ndone 0\nj 1 a 1 - b\n");
  EXPECT_EQ(m.rfind("g.txt:5:", 0), 0u) << m;
  EXPECT_NE(m.find("node count, 3, right?"), std::string::npos) << m;
  const std::string too_many = importError("g 6 done\na 0\ndone 0\nj 1 done 1 - a\n");
  EXPECT_NE(too_many.find("node count right?"), std::string::npos) << too_many;
}

TEST(LegacyImport, UnknownNameIsReportedWithItsLine) {
  const std::string m = importError("g 2 done\na 0\ndone 0\nj 2 done 1 -\n a\n ghost\n");
  EXPECT_EQ(m, "g.txt:6: unknown node 'ghost' in hyper-arc 'j'");
  const std::string head = importError("g 2 top\na 0\ndone 0\nj 1 done 1 - a\n");
  EXPECT_EQ(head.rfind("g.txt:1:", 0), 0u) << head;
  EXPECT_NE(head.find("head node 'top'"), std::string::npos) << head;
}

TEST(LegacyImport, TruncatedRecordIsReported) {
  const std::string m = importError("g 2 done\na 0\ndone 0\nj 2 done 1 - a\n");
  EXPECT_EQ(m,
            "g.txt:4: truncated record: end of file where child 2 of 2 of hyper-arc 'j' was "
            "expected");
  const std::string cost = importError("g 2 done\na 0\ndone 0\nj 1 done cheap - a\n");
  EXPECT_NE(cost.find("'cheap' is not a number"), std::string::npos) << cost;
}

TEST(LegacyImport, CyclicLowerGraphIsReported) {
  const std::string m = testing::loadError(kData + "/self_ref.txt");
  EXPECT_NE(m.find("includes itself"), std::string::npos) << m;
}

// A fresh folder under the test temp dir holding `files` (name -> text).
std::filesystem::path writeFolder(const std::string& name,
                                  const std::vector<std::pair<std::string, std::string>>& files) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  return dir;
}

TEST(LegacyImport, ALongChainOfLowerGraphsIsAnErrorNotAStackOverflow) {
  // 3,000 files, each naming the next as the lower graph of its only hyper-arc.
  std::vector<std::pair<std::string, std::string>> files;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const std::string lower = i + 1 < n ? "g" + std::to_string(i + 1) + ".txt" : "-";
    files.push_back(
        {"g" + std::to_string(i) + ".txt",
         "g" + std::to_string(i) + " 2 done\na 0\ndone 0\nj 1 done 1 " + lower + " a\n"});
  }
  const auto dir = writeFolder("legacy_chain", files);
  const std::string m = testing::loadError(dir / "g0.txt");
  EXPECT_NE(m.find("nests lower graphs more than 32 files deep"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
  // A chain within the bound imports, and each level adds its cost.
  EXPECT_DOUBLE_EQ(
      cheapestSolutionCost(*loadGraphSpec(dir / ("g" + std::to_string(n - 20) + ".txt"))), 1.0);
}

TEST(LegacyImport, ALowerGraphNamedByManyArcsIsImportedOnce) {
  // Each file names the next twice: without memoisation these 30 levels would be 2^30 imports.
  std::vector<std::pair<std::string, std::string>> files;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    const std::string lower = i + 1 < n ? "g" + std::to_string(i + 1) + ".txt" : "-";
    files.push_back(
        {"g" + std::to_string(i) + ".txt",
         "g 3 done\na 0\nb 0\ndone 0\nj 1 b 1 " + lower + " a\nk 1 done 1 " + lower + " b\n"});
  }
  const auto dir = writeFolder("legacy_diamonds", files);
  // Cost doubles per level: 2^30 at the top.
  EXPECT_DOUBLE_EQ(cheapestSolutionCost(*loadGraphSpec(dir / "g0.txt")), 1073741824.0);
}

TEST(LegacyImport, ALowerGraphMustBeInTheSpecsFolder) {
  const auto dir =
      writeFolder("legacy_confined", {{"sub.txt", "s 2 done\na 0\ndone 0\nj 1 done 1 - a\n"}});
  for (const std::string lower : {"/etc/passwd", "../legacy/tool.txt", "../../../../etc/passwd"}) {
    std::ofstream(dir / "top.txt") << "t 2 done\na 0\ndone 0\nj 1 done 1 " << lower << " a\n";
    const std::string m = testing::loadError(dir / "top.txt");
    EXPECT_EQ(m.rfind((dir / "top.txt").string() + ":4: lower graph '" + lower + "' is ", 0), 0u)
        << m;
    EXPECT_EQ(m.find("root:"), std::string::npos) << "no contents of the other file: " << m;
  }
  std::filesystem::create_symlink("/etc/passwd", dir / "link.txt");
  std::ofstream(dir / "top.txt") << "t 2 done\na 0\ndone 0\nj 1 done 1 link.txt a\n";
  EXPECT_NE(testing::loadError(dir / "top.txt").find("is outside the folder"), std::string::npos);
  std::ofstream(dir / "top.txt") << "t 2 done\na 0\ndone 0\nj 1 done 1 sub.txt a\n";
  EXPECT_DOUBLE_EQ(cheapestSolutionCost(*loadGraphSpec(dir / "top.txt")), 1.0);
  EXPECT_NE(testing::loadError(dir / "missing.txt").find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace tamp::idan
