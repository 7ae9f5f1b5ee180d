// `tamp run` on the kitchen domain through the binary: both planners set the paper's table for
// two, the run limits apply, a run's trace renders, a graph spec file is run (by `compare` too,
// for TMP-IDAN's runs), and what is not built is a usage error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

using tamp::test::runTamp;

TEST(CliKitchen, BothPlannersSetThePapersTable) {
  for (const std::string planner : {"idan", "lama"}) {
    const auto r = runTamp("run --domain kitchen --diners 2 --planner " + planner);
    ASSERT_EQ(r.exit_code, 0) << planner << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["domain"], "kitchen");
    EXPECT_EQ(j["world"], "symbolic");  // the default world of kitchen
    EXPECT_EQ(j["status"], "solved");
  }
  const auto limited = runTamp("run --domain kitchen --diners 2 --memory-limit 1K");
  EXPECT_EQ(limited.exit_code, 5) << limited.err;
  EXPECT_EQ(nlohmann::json::parse(limited.out)["status"], "memory_limit");
}

// A sweep's record is the run's: the kitchen's own columns (agents, diners...) are not lost.
TEST(CliKitchen, CompareWritesTheRecordRunWrites) {
  const auto run = runTamp("run --domain kitchen --diners 2 --seed 1 --planner lama");
  const auto sweep =
      runTamp("compare --domain kitchen --diners 2 --seeds 1 --planners lama --world symbolic");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const auto one = nlohmann::ordered_json::parse(run.out);
  const auto swept = nlohmann::ordered_json::parse(sweep.out);
  std::vector<std::string> run_columns, sweep_columns;
  for (const auto& [key, value] : one.items()) run_columns.push_back(key);
  for (const auto& [key, value] : swept.items()) sweep_columns.push_back(key);
  EXPECT_EQ(sweep_columns, run_columns);
  ASSERT_TRUE(swept["agents"].is_array());
  EXPECT_EQ(swept["agents"].size(), 3u);
  for (std::size_t a = 0; a < 3; ++a)
    EXPECT_EQ(swept["agents"][a]["mp_attempts"], one["agents"][a]["mp_attempts"]) << a;
  EXPECT_EQ(swept["diners"], 2);
  EXPECT_EQ(swept["plates_set"], one["plates_set"]);
}

TEST(CliKitchen, RadishesAreAnOptionRecordedInTheRun) {
  // Two diners, three radishes: a seeded layout (not the paper's two), every radish put back.
  for (const std::string planner : {"idan", "gbfs-ff"}) {
    const auto r =
        runTamp("run --domain kitchen --diners 2 --radishes 3 --seed 4 --planner " + planner);
    ASSERT_EQ(r.exit_code, 0) << planner << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["radishes"], 3) << planner;
    EXPECT_EQ(j["planner_options"]["radishes"], "3") << planner;
    EXPECT_EQ(j["status"], "solved") << planner;
  }
  const auto none = runTamp("run --domain kitchen --diners 3 --radishes 0");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  const auto j = nlohmann::json::parse(none.out);
  EXPECT_EQ(j["radishes"], 0);
  EXPECT_EQ(j["objects_rearranged"], 0);  // no radish to move aside
  // The default is one per diner; compare records carry the count too.
  EXPECT_EQ(nlohmann::json::parse(runTamp("run --domain kitchen --diners 3").out)["radishes"], 3);
  const auto sweep =
      runTamp("compare --domain kitchen --diners 2 --seeds 1 --planners idan --radishes 1");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_EQ(nlohmann::json::parse(sweep.out)["planner_options"]["radishes"], "1");
  // Only kitchen has radishes; a negative count is refused.
  EXPECT_EQ(runTamp("run --domain hanoi --radishes 2").exit_code, 2);
  EXPECT_EQ(runTamp("run --domain kitchen --radishes -1").exit_code, 2);
}

TEST(CliKitchen, PddlWriteTakesTheRadishCount) {
  const std::string dir = ::testing::TempDir() + "kitchen_write_" + std::to_string(getpid());
  const auto r = runTamp("pddl-write kitchen --size 2 --radishes 3 --seed 4 -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string problem = dir + "/kitchen-strips-r3-2-4.pddl";
  ASSERT_TRUE(std::filesystem::exists(problem)) << r.out;
  std::ifstream in(problem);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("radish3"), std::string::npos);
  EXPECT_EQ(text.find("radish4"), std::string::npos);
  EXPECT_EQ(runTamp("pddl-write hanoi --size 3 --radishes 2 -o " + dir).exit_code, 2);
  std::filesystem::remove_all(dir);
}

TEST(CliKitchen, ARunsTraceIsWrittenAndRendered) {
  const std::string dir = ::testing::TempDir() + "kitchen_trace_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const auto run = runTamp("run --domain kitchen --diners 2 --trace " + dir + "/k.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto render = runTamp("render " + dir + "/k.json --out " + dir + "/pics");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  for (const char* file : {"start.svg", "end.svg", "network.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/pics/" + file)) << file;
  std::filesystem::remove_all(dir);
}

TEST(CliKitchen, AGraphSpecFileIsRunOrReportedWithItsLine) {
  const auto run = runTamp("run --domain kitchen --diners 2 --graph " TAMP_DOMAINS_DIR
                           "/kitchen/kitchen.graph.yaml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["status"], "solved");
  const std::string bad = ::testing::TempDir() + "/bad_kitchen.graph.yaml";
  std::ofstream(bad) << "graph: g\nroot: INIT\nnodes:\n  - {name: s, terminal: success}\n"
                        "hyperarcs:\n  - {name: a, children: [ghost], parent: s, cost: 1}\n";
  const auto r = runTamp("run --domain kitchen --diners 2 --graph " + bad);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(bad + ":6: unknown node 'ghost'"), std::string::npos) << r.err;
  const auto pddl = runTamp("run --domain kitchen --planner gbfs-ff --graph " + bad);
  EXPECT_EQ(pddl.exit_code, 2) << pddl.err;
  EXPECT_NE(pddl.err.find("--graph: only --domain kitchen --planner idan"), std::string::npos)
      << pddl.err;
}

TEST(CliKitchen, CompareRunsTheGraphSpecFileForTmpIdanOnly) {
  const std::string folded = TAMP_DOMAINS_DIR "/kitchen/kitchen_folded.graph.yaml";
  for (const std::string isolate : {"", " --isolate"}) {
    const auto sweep = runTamp(
        "compare --domain kitchen --diners 2 --seeds 1 --planners "
        "idan,gbfs-ff --graph " +
        folded + isolate);
    ASSERT_EQ(sweep.exit_code, 0) << isolate << "\n" << sweep.err;
    std::istringstream lines(sweep.out);
    std::vector<nlohmann::json> records;
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) records.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(records.size(), 2u) << isolate;
    EXPECT_EQ(records[0]["planner"], "idan");
    EXPECT_EQ(records[0]["planner_options"]["graph"], "kitchen_folded") << isolate;
    EXPECT_EQ(records[0]["depth"], 6) << "the folded graph: three graphs per serving";
    EXPECT_EQ(records[1]["planner"], "gbfs-ff");
    EXPECT_FALSE(records[1]["planner_options"].contains("graph")) << isolate;
    for (const auto& r : records) EXPECT_EQ(r["status"], "solved") << r["planner"];
  }
  const auto help = runTamp("compare --help");
  EXPECT_NE(help.out.find("--graph"), std::string::npos) << help.out;
  // A spec that does not load stops the sweep before its first run.
  const std::string bad = ::testing::TempDir() + "/bad_compare.graph.yaml";
  std::ofstream(bad) << "graph: g\nroot: INIT\n";
  const auto r = runTamp("compare --domain kitchen --diners 2 --planners idan --graph " + bad);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(bad + ":"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  for (const std::string args : {"--domain kitchen --planners gbfs-ff", "--domain hanoi"}) {
    const auto usage = runTamp("compare " + args + " --graph " + folded);
    EXPECT_EQ(usage.exit_code, 2) << args << "\n" << usage.err;
    EXPECT_NE(usage.err.find("--graph: only --domain kitchen with idan"), std::string::npos)
        << usage.err;
  }
}

TEST(CliKitchen, WhatIsNotBuiltIsAUsageError) {
  for (const auto& [args, expected] :
       {std::pair<std::string, std::string>{"run --domain kitchen --world geometric --diners 3",
                                            "the paper's problem only"},
        {"run --domain kitchen --world geometric --radishes 3", "the paper's problem only"},
        {"run --domain kitchen --failures", "no failure model yet"},
        {"run --domain kitchen --planner astar-ff@chain", "kitchen has one encoding"}}) {
    const auto r = runTamp(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  }
}

}  // namespace
