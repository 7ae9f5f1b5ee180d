// The same command and seed give the same records apart from timings: in the symbolic world for
// TMP-IDAN and the PDDL baseline (failures on, so the failure model's seeds count too), within
// one sweep and across processes. The geometric world is in cli_determinism_geometric_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "json_lines.h"
#include "record_difference.h"

namespace {

using tamp::test::recordDifference;
using tamp::test::runTamp;

std::vector<nlohmann::json> records(const std::string& text) {
  return tamp::test::parseJsonLines(text);
}

TEST(RecordDifference, IgnoresTimingsAndSeesEverythingElse) {
  const auto a = nlohmann::json::parse(
      R"({"tp_time_s":1.0,"peak_memory_mb":3,"code_version":"x","depth":4,"status":"solved"})");
  auto b = a;
  b["tp_time_s"] = 2.0;
  b["peak_memory_mb"] = 9;
  b["code_version"] = "y";
  EXPECT_EQ(recordDifference(a, b), "");
  b["depth"] = 5;
  EXPECT_EQ(recordDifference(a, b), "depth: 4 -> 5");
  b = a;
  b["extra"] = 1;
  EXPECT_EQ(recordDifference(a, b), "extra: null -> 1");
}

TEST(CliDeterminism, SymbolicRunsRepeatForBothPlanners) {
  for (const std::string planner : {"idan", "lama"})
    for (const char* seed : {"3", "11"}) {
      const std::string args =
          "run --world symbolic --failures --objects 24 --planner " + planner + " --seed " + seed;
      const auto first = runTamp(args), second = runTamp(args);
      ASSERT_EQ(first.exit_code, 0) << args << "\n" << first.err;
      ASSERT_EQ(second.exit_code, 0) << args << "\n" << second.err;
      const auto a = nlohmann::json::parse(first.out), b = nlohmann::json::parse(second.out);
      EXPECT_GT(a["executions"].get<int>(), 0) << args;
      EXPECT_EQ(recordDifference(a, b), "") << args;
    }
}

TEST(CliDeterminism, ASweepRepeatsAndAgreesWithSingleRuns) {
  // In one process the runs follow a warm-up and each other: nothing may carry over.
  const std::string sweep =
      "compare --world symbolic --failures --objects 8,16 --seeds 3 --planners idan,lama --out -";
  const auto first = records(runTamp(sweep).out), second = records(runTamp(sweep).out);
  ASSERT_EQ(first.size(), 12u);
  ASSERT_EQ(second.size(), 12u);
  for (std::size_t i = 0; i < first.size(); ++i)
    EXPECT_EQ(recordDifference(first[i], second[i]), "") << i;
  for (const auto& r : first) {
    const auto single =
        runTamp("run --world symbolic --failures --planner " + r["planner"].get<std::string>() +
                " --objects " + r["objects"].dump() + " --seed " + r["seed"].dump());
    EXPECT_EQ(recordDifference(r, nlohmann::json::parse(single.out)), "") << r.dump();
  }
}

}  // namespace
