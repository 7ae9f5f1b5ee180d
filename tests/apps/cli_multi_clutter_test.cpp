// `tamp run --domain multi_clutter` through the binary: both planners' records with the
// allocation, and the usage errors of what is not built yet.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

using tamp::test::runTamp;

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

TEST(CliMultiClutter, WhatIsNotBuiltIsAUsageError) {
  const auto geometric = runTamp(
      "run --domain multi_clutter --world geometric --objects 8 --targets 2 --planner idan");
  EXPECT_EQ(geometric.exit_code, 2);
  EXPECT_NE(geometric.err.find("--world symbolic only"), std::string::npos) << geometric.err;
  const auto encoding = runTamp(kRun + "--planner astar-ff@chain");
  EXPECT_EQ(encoding.exit_code, 2);
  EXPECT_NE(encoding.err.find("--planner astar-ff@chain"), std::string::npos) << encoding.err;
  const auto targets =
      runTamp("run --domain multi_clutter --world symbolic --objects 4 --targets 5 --planner idan");
  EXPECT_EQ(targets.exit_code, 2);
  EXPECT_NE(targets.err.find("--targets 5"), std::string::npos) << targets.err;
}

}  // namespace
