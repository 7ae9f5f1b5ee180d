// `tamp run` / `tamp compare --domain multi_clutter` through the binary: both planners' records
// with the allocation, a sweep's records equal to the single runs', and the usage errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "json_lines.h"
#include "record_difference.h"

namespace {

using tamp::test::runTamp;

// The record without its measurements, the robots' included (recordDifference compares nested
// objects whole).
nlohmann::json withoutMeasurements(nlohmann::json record) {
  for (auto& robot : record.at("robots")) {
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [field, value] : robot.items())
      if (!tamp::test::isMeasurement(field)) kept[field] = value;
    robot = kept;
  }
  return record;
}

const std::string kRun = "run --domain multi_clutter --world symbolic --objects 8 --targets 2 ";

TEST(CliMultiClutter, BothPlannersWriteARecordWithTheAllocation) {
  for (const std::string planner : {"idan", "astar-ff", "gbfs-ff+alloc"}) {
    const auto r = runTamp(kRun + "--seed 2 --planner " + planner);
    ASSERT_EQ(r.exit_code, 0) << planner << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("domain"), "multi_clutter");
    EXPECT_EQ(j.at("planner"), planner);
    EXPECT_EQ(j.at("status"), "solved");
    EXPECT_EQ(j.at("targets"), 2);
    EXPECT_EQ(j.at("allocation").at("method"), planner == "astar-ff" ? "search" : "utility");
    ASSERT_EQ(j.at("allocation").at("tasks").size(), 2u);
    for (const auto& t : j.at("allocation").at("tasks")) {
      EXPECT_FALSE(t.at("retrieved_by").is_null());
      if (planner != "astar-ff") {
        EXPECT_EQ(t.at("robot"), t.at("retrieved_by"));
      }
    }
    EXPECT_EQ(j.at("robots").size(), 2u);
  }
}

TEST(CliMultiClutter, CompareWritesTheRecordOfEachRunAsRunDoes) {
  for (const bool isolate : {false, true}) {
    const auto r =
        runTamp(std::string("compare ") + (isolate ? "--isolate " : "") +
                "--domain multi_clutter --world symbolic --objects 8,12 --targets 3 --seeds 2 "
                "--planners idan,astar-ff+alloc --out -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto records = tamp::test::parseJsonLines(r.out);
    ASSERT_EQ(records.size(), 8u);  // 2 sizes x 2 seeds x 2 planners
    std::size_t k = 0;
    for (const std::size_t objects : {8, 12})
      for (const int seed : {1, 2})
        for (const std::string planner : {"idan", "astar-ff+alloc"}) {
          const auto& record = records[k++];
          EXPECT_EQ(record.at("objects"), objects);
          EXPECT_EQ(record.at("seed"), seed);
          EXPECT_EQ(record.at("planner"), planner);
          EXPECT_EQ(record.at("targets"), 3);
          EXPECT_EQ(record.at("allocation").at("tasks").size(), 3u);
          const auto single = runTamp("run --domain multi_clutter --world symbolic --objects " +
                                      std::to_string(objects) + " --targets 3 --seed " +
                                      std::to_string(seed) + " --planner " + planner);
          ASSERT_EQ(single.exit_code, 0) << single.err;
          EXPECT_EQ(
              tamp::test::recordDifference(withoutMeasurements(record),
                                           withoutMeasurements(nlohmann::json::parse(single.out))),
              "")
              << planner << ", " << objects << " objects, seed " << seed
              << (isolate ? ", isolated" : "");
        }
  }
  const auto targets = runTamp(
      "compare --domain multi_clutter --world symbolic --objects 4,8 --targets 5 --seeds 1 "
      "--planners idan");
  EXPECT_EQ(targets.exit_code, 2);
  EXPECT_NE(targets.err.find("--targets 5: more than --objects 4"), std::string::npos)
      << targets.err;
}

TEST(CliMultiClutter, ResumeTellsRunsOfOtherTargetsApart) {
  const std::string out = ::testing::TempDir() + "/multi_clutter_resume.jsonl";
  std::filesystem::remove(out);
  const std::string base =
      "compare --domain multi_clutter --world symbolic --objects 8 --seeds 2 --planners idan "
      "--resume --out " +
      out;
  const auto count = [&] { return tamp::test::parseJsonLines(tamp::test::slurp(out)).size(); };
  ASSERT_EQ(runTamp(base + " --targets 2").exit_code, 0);
  ASSERT_EQ(count(), 2u);
  const auto again = runTamp(base + " --targets 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("2 runs already in"), std::string::npos) << again.err;
  EXPECT_EQ(count(), 2u);
  ASSERT_EQ(runTamp(base + " --targets 3").exit_code, 0);
  EXPECT_EQ(count(), 4u);
}

TEST(CliMultiClutter, BadRunsAreUsageErrors) {
  const auto large = runTamp(
      "run --domain multi_clutter --world geometric --objects 65 --targets 2 --planner idan");
  EXPECT_EQ(large.exit_code, 2);
  EXPECT_NE(large.err.find("at most 64 objects"), std::string::npos) << large.err;
  const auto encoding = runTamp(kRun + "--planner astar-ff@chain");
  EXPECT_EQ(encoding.exit_code, 2);
  EXPECT_NE(encoding.err.find("--planner astar-ff@chain"), std::string::npos) << encoding.err;
  const auto targets =
      runTamp("run --domain multi_clutter --world symbolic --objects 4 --targets 5 --planner idan");
  EXPECT_EQ(targets.exit_code, 2);
  EXPECT_NE(targets.err.find("--targets 5"), std::string::npos) << targets.err;
}

}  // namespace
