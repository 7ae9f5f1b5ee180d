// `tamp run` on the kitchen domain through the binary: both planners set the paper's table for
// two, the run limits apply, a run's trace renders, and what is not built is a usage error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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

TEST(CliKitchen, WhatIsNotBuiltIsAUsageError) {
  for (const auto& [args, expected] :
       {std::pair<std::string, std::string>{"run --domain kitchen --world geometric",
                                            "the geometric kitchen world"},
        {"run --domain kitchen --failures", "no failure model yet"},
        {"run --domain kitchen --planner astar-ff@chain", "kitchen has one encoding"}}) {
    const auto r = runTamp(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  }
}

}  // namespace
