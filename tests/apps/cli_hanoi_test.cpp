// `tamp run` / `tamp compare` on the Hanoi domain: both planners end to end through the binary,
// the records they write, and the usage errors of what is not built yet.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "json_lines.h"

namespace {

using tamp::test::runTamp;

void expectUsageError(const std::string& args, const std::string& expected) {
  const auto r = runTamp(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST(CliHanoi, BothPlannersSolveTheSymbolicWorld) {
  const auto idan = runTamp("run --domain hanoi --planner idan --disks 3 --policy schedule");
  ASSERT_EQ(idan.exit_code, 0) << idan.err;
  const auto j = nlohmann::json::parse(idan.out);
  EXPECT_EQ(j["domain"], "hanoi");
  EXPECT_EQ(j["world"], "symbolic");  // the default world of hanoi
  EXPECT_EQ(j["objects"], 3);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["depth"], 7);
  EXPECT_EQ(j["objects_rearranged"], 7);
  EXPECT_EQ(j["planner_options"]["policy"], "schedule");

  const auto pddl =
      runTamp("run --domain hanoi --world symbolic --planner astar-lmcut --disks 3 --seed 2");
  ASSERT_EQ(pddl.exit_code, 0) << pddl.err;
  const auto p = nlohmann::json::parse(pddl.out);
  EXPECT_EQ(p["planner"], "astar-lmcut");
  EXPECT_EQ(p["seed"], 2);
  EXPECT_EQ(p["objects_rearranged"], 7);
  EXPECT_EQ(p["executions"], 17);  // 7 picks, 7 places, 3 hand-overs: the optimum
}

// --scene names the scene; the record says which. In the blocking scene both arms reach every
// rod: no hand-over (7 picks, 7 places).
TEST(CliHanoi, TheSceneIsChosenByName) {
  const auto r = runTamp("run --domain hanoi --planner idan --disks 3 --scene blocking");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["planner_options"]["scene"], "blocking");
  EXPECT_EQ(j["objects_rearranged"], 7);
  EXPECT_EQ(j["executions"], 14);
}

// With the failure model both planners meet failed executions and still reach the goal.
TEST(CliHanoi, BothPlannersSolveTheSymbolicWorldWithFailures) {
  for (const char* planner : {"idan", "gbfs-ff"}) {
    const auto r = runTamp(std::string("run --domain hanoi --world symbolic --disks 5 --seed 1 "
                                       "--failures --planner ") +
                           planner);
    ASSERT_EQ(r.exit_code, 0) << planner << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["failures"], true) << planner;
    EXPECT_EQ(j["status"], "solved") << planner;
    EXPECT_GT(j["execution_failures"].get<int>(), 0) << planner;
  }
}

TEST(CliHanoi, CompareWritesARecordPerRun) {
  const auto r = runTamp(
      "compare --domain hanoi --world symbolic --disks 3,4 --seeds 1 --planners idan,gbfs-ff "
      "--policy oracle");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = tamp::test::parseJsonLines(r.out);
  ASSERT_EQ(records.size(), 4u);
  for (const auto& record : records) {
    EXPECT_EQ(record["domain"], "hanoi");
    EXPECT_EQ(record["status"], "solved");
  }
  EXPECT_EQ(records[2]["objects"], 4);
  EXPECT_EQ(records[2]["depth"], 15);
}

// The earlier software's reset adds work, not choices: the same moves and depth either way.
TEST(CliHanoi, TheReplayingResetMakesTheSameRun) {
  std::vector<nlohmann::json> runs;
  for (const char* reset : {"in-place", "replay-all"}) {
    const auto r = runTamp(std::string("run --domain hanoi --planner idan --disks 5 --policy ") +
                           "lookahead --network-reset " + reset);
    ASSERT_EQ(r.exit_code, 0) << reset << "\n" << r.err;
    runs.push_back(nlohmann::json::parse(r.out));
    EXPECT_EQ(runs.back()["planner_options"]["network_reset"], reset);
  }
  EXPECT_EQ(runs[0]["depth"], 31);
  EXPECT_EQ(runs[1]["depth"], runs[0]["depth"]);
  EXPECT_EQ(runs[1]["executions"], runs[0]["executions"]);
  EXPECT_EQ(runs[1]["hyperarcs_evaluated"], runs[0]["hyperarcs_evaluated"]);
  expectUsageError("run --domain hanoi --world symbolic --network-reset scan",
                   "expected in-place or replay-all");
  expectUsageError("run --domain kitchen --network-reset replay-all",
                   "only --domain hanoi takes it");
  expectUsageError("compare --domain clutter --world symbolic --network-reset replay-all",
                   "only --domain hanoi takes it");
  expectUsageError("run --domain kitchen --scene x.json", "only --domain clutter takes a scene");
}

TEST(CliHanoi, WhatIsNotBuiltIsAUsageError) {
  expectUsageError("run --domain hanoi --world geometric --disks 13", "hanoi takes 1 to 12 disks");
  expectUsageError("run --domain hanoi --world symbolic --disks 13", "hanoi takes 1 to 12 disks");
  expectUsageError("run --domain hanoi --world symbolic --policy nosuch",
                   "expected schedule, oracle, uniform or lookahead");
  expectUsageError("run --domain hanoi --world symbolic --planner astar-ff@chain",
                   "hanoi has one PDDL encoding");
  expectUsageError("run --domain clutter --world symbolic --policy oracle",
                   "only --domain hanoi has move policies");
  expectUsageError("run --domain hanoi --world symbolic --scene nosuch",
                   "hanoi's scenes are standard, tight and blocking");
  expectUsageError("run --domain kitchen --world symbolic --scene blocking",
                   "only --domain clutter takes a scene file");
  expectUsageError("run --domain pick_place --world symbolic",
                   "expected clutter, hanoi, kitchen or multi_clutter");
}

}  // namespace
