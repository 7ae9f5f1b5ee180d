// End to end through the `tamp` binary: demo, graph check, run and compare; exit codes and the
// one-line errors of the README.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "json_lines.h"

namespace {

using tamp::test::runTamp;

TEST(CliDemo, GrowsTheScriptedNetworkAndWritesDot) {
  const std::string dot = ::testing::TempDir() + "/demo_network.dot";
  const auto r = runTamp("demo --no-svg --out " + dot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Network: solved at depth d = 4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("retry"), std::string::npos);
  EXPECT_NE(tamp::test::slurp(dot).find("digraph network"), std::string::npos);
}

TEST(CliDemo, AnOutputPathIsOneArgumentWhateverItHolds) {
  // Quotes and a shell command in the name: a shell-built command line would run `touch`.
  const std::string dot = ::testing::TempDir() + "/x';touch PWNED;'.dot";
  const std::string svg = ::testing::TempDir() + "/x';touch PWNED;'.svg";
  std::filesystem::remove("PWNED");
  const auto r = runTamp(std::vector<std::string>{"demo", "--out", dot});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists("PWNED"));
  EXPECT_NE(tamp::test::slurp(dot).find("digraph network"), std::string::npos);
  if (r.out.find("SVG written to " + svg) != std::string::npos)
    EXPECT_NE(tamp::test::slurp(svg).find("<svg"), std::string::npos);
  else
    EXPECT_NE(r.out.find("Graphviz' dot is not installed"), std::string::npos) << r.out;
}

TEST(CliGraph, CheckReportsABadSpecWithItsLine) {
  const auto ok = runTamp("graph check " TAMP_DOMAINS_DIR "/hanoi/hanoi.graph.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("nodes 20"), std::string::npos) << ok.out;
  const std::string bad = ::testing::TempDir() + "/bad.graph.yaml";
  std::ofstream(bad) << "graph: g\nroot: INIT\nnodes:\n  - {name: s, terminal: success}\n"
                        "hyperarcs:\n  - {name: a, children: [ghost], parent: s, cost: 1}\n";
  const auto r = runTamp("graph check " + bad);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(bad + ":6: unknown node 'ghost'"), std::string::npos) << r.err;
}

TEST(CliPlan, ReportsWhatRelevanceAnalysisDropped) {
  // (noted) is added and never read: relevance analysis drops it, and the output says so.
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "/relevance_domain.pddl",
                    problem = dir + "/relevance_problem.pddl";
  std::ofstream(domain) << "(define (domain d) (:requirements :strips) (:predicates (p) (q) "
                           "(noted)) (:action a :parameters () :precondition (p) :effect (and "
                           "(q) (noted))))";
  std::ofstream(problem) << "(define (problem q) (:domain d) (:init (p)) (:goal (q)))";
  const auto json = runTamp("plan " + domain + " " + problem + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["irrelevant_atoms"], 1) << json.out;
  EXPECT_EQ(j["irrelevant_operators"], 0) << json.out;
  const auto text = runTamp("plan " + domain + " " + problem);
  EXPECT_NE(text.out.find("relevance analysis dropped 1 atoms and 0 operators"), std::string::npos)
      << text.out;
}

TEST(CliRun, WritesOneCompleteRecordPerRun) {
  const auto r = runTamp("run --world symbolic --planner idan --objects 16 --seed 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"schema",
                            "code_version",
                            "domain",
                            "planner",
                            "planner_options",
                            "world",
                            "objects",
                            "seed",
                            "failures",
                            "status",
                            "depth",
                            "retry_graphs",
                            "tp_time_s",
                            "tp_graph_s",
                            "tp_search_s",
                            "tp_grounding_s",
                            "replans",
                            "kb_time_s",
                            "mp_time_s",
                            "mp_attempts",
                            "executions",
                            "execution_failures",
                            "objects_rearranged",
                            "blocking_set_size",
                            "states_expanded",
                            "states_generated",
                            "peak_memory_mb",
                            "wall_time_s",
                            "mp_failures"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_TRUE(j["mp_failures"].empty()) << "the symbolic world counts no motion failures";
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["objects"], 16);
  EXPECT_EQ(j["depth"].get<int>(), j["blocking_set_size"].get<int>() + 1);
}

TEST(CliRun, LimitsAndBadOptionsHaveTheirExitCodes) {
  const auto limit =
      runTamp("run --world symbolic --planner astar-blind --objects 64 --seed 1 --time-limit 0.2");
  EXPECT_EQ(limit.exit_code, 5) << limit.err;
  EXPECT_EQ(nlohmann::json::parse(limit.out)["status"], "time_limit");
  // TMP-IDAN is held to the same budget: 100,000 objects need far more than a millisecond.
  const auto idan =
      runTamp("run --world symbolic --planner idan --objects 100000 --seed 1 --time-limit 0.001");
  EXPECT_EQ(idan.exit_code, 5) << idan.err;
  const auto idan_record = nlohmann::json::parse(idan.out);
  EXPECT_EQ(idan_record["status"], "time_limit");
  // The overall limit bounds the instance's generation too (300,000 objects take seconds), and
  // the record's wall time counts it.
  for (const char* planner : {"idan", "lama"}) {
    const auto generating =
        runTamp(std::string("run --world symbolic --objects 300000 --seed 1 --planner ") + planner +
                " --wall-time-limit 0.3");
    EXPECT_EQ(generating.exit_code, 5) << planner << "\n" << generating.err;
    const auto record = nlohmann::json::parse(generating.out);
    EXPECT_EQ(record["status"], "time_limit") << planner;
    EXPECT_NE(record["error"].get<std::string>().find("generated table"), std::string::npos)
        << record.dump();
    EXPECT_GE(record["wall_time_s"].get<double>(), 0.3) << planner;
  }
  // A memory limit below any process's size ends both planners' runs, alone or isolated (the
  // sweep passes it on to its child runs).
  for (const char* planner : {"idan", "lama"}) {
    const auto small = runTamp(std::string("run --world symbolic --objects 8 --seed 1 --planner ") +
                               planner + " --memory-limit 1K");
    EXPECT_EQ(small.exit_code, 5) << planner << "\n" << small.err;
    const auto record = nlohmann::json::parse(small.out);
    EXPECT_EQ(record["status"], "memory_limit") << planner;
    EXPECT_EQ(record["planner_options"]["memory_limit"], "1K") << planner;
  }
  const auto swept = runTamp(
      "compare --isolate --world symbolic --objects 8 --seeds 1 --planners idan,lama "
      "--memory-limit 1K --out -");
  EXPECT_EQ(swept.exit_code, 0) << swept.err;
  for (const auto& record : tamp::test::parseJsonLines(swept.out))
    EXPECT_EQ(record["status"], "memory_limit") << record.dump();
  EXPECT_EQ(tamp::test::parseJsonLines(swept.out).size(), 2u) << swept.out;
  EXPECT_EQ(runTamp("run --world symbolic --memory-limit 4Q").exit_code, 2);
  const auto counted =
      runTamp("run --world symbolic --planner astar-ff --objects 8 --seed 4 --count-states");
  EXPECT_EQ(counted.exit_code, 0) << counted.err;
  EXPECT_EQ(nlohmann::json::parse(counted.out)["reachable_states"], 2808);  // the counts encoding
  const auto planner = runTamp("run --planner astar-magic");
  EXPECT_EQ(planner.exit_code, 2);
  EXPECT_NE(planner.err.find("--planner astar-magic: expected"), std::string::npos) << planner.err;
  const auto world = runTamp("run --world nowhere");
  EXPECT_EQ(world.exit_code, 2);
  EXPECT_NE(world.err.find("expected symbolic or geometric"), std::string::npos) << world.err;
}

TEST(CliRun, GeometricWorldRunsEndToEnd) {
  // Seed 4: its target needs no push.
  const auto run = runTamp("run --world geometric --planner idan --objects 4 --seed 4");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto record = nlohmann::json::parse(run.out);
  EXPECT_EQ(record["world"], "geometric");
  EXPECT_EQ(record["status"], "solved");
  EXPECT_GT(record["mp_attempts"].get<double>(), 0.0);
  for (const char* cause : {"no_grasp_ik", "invalid_start", "invalid_pre_grasp", "no_path",
                            "push_rejected", "no_place_pose"})
    EXPECT_TRUE(record["mp_failures"].contains(cause)) << cause;
}

TEST(CliCompare, ShardsPartitionTheSweep) {
  const std::string args =
      "compare --world symbolic --objects 4,8 --seeds 2 --planners idan,astar-ff --out -";
  const auto all = runTamp(args);
  const auto one = runTamp(args + " --shard 1/2"), two = runTamp(args + " --shard 2/2");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  auto lines = [](const std::string& text) {
    std::size_t n = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) n += !line.empty();
    return n;
  };
  EXPECT_EQ(lines(all.out), 8u);
  EXPECT_EQ(lines(one.out) + lines(two.out), 8u);
  EXPECT_EQ(lines(one.out), 4u);
  EXPECT_EQ(runTamp(args + " --shard 3/2").exit_code, 2);
}

TEST(CliCompare, ARunThatThrowsWritesAnInternalErrorRecordAndTheSweepGoesOn) {
  // A run that throws (the fault injected on seed 2, as a bug would throw) still writes its
  // record, and the runs after it run.
  setenv("TAMP_TEST_THROW_SEED", "2", 1);
  const auto r = runTamp("compare --world symbolic --objects 4 --seeds 3 --planners idan --out -");
  unsetenv("TAMP_TEST_THROW_SEED");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::vector<nlohmann::json> records = tamp::test::parseJsonLines(r.out);
  ASSERT_EQ(records.size(), 3u) << r.out;
  EXPECT_EQ(records[0]["status"], "solved");
  EXPECT_EQ(records[1]["status"], "internal_error");
  EXPECT_EQ(records[1]["seed"], 2);
  EXPECT_EQ(records[1]["planner"], "idan");
  EXPECT_NE(records[1]["error"].get<std::string>().find("injected fault"), std::string::npos)
      << records[1]["error"];
  EXPECT_EQ(records[2]["status"], "solved");
  EXPECT_EQ(records[2]["error"], "");
  EXPECT_NE(r.err.find("1 runs ended in an internal error"), std::string::npos) << r.err;
}

}  // namespace
