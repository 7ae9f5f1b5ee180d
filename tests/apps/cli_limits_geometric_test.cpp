// The overall time limit of a geometric run (--wall-time-limit): a 16-object run that plans
// motions for minutes ends with status time_limit and exit 5, for both planners, alone and in an
// isolated sweep (which passes the limit on to its child). How far past the limit a run stops is
// a timing, measured and reported in docs/results/, not asserted here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "json_lines.h"

namespace {

TEST(CliLimitsGeometric, TheWallTimeLimitEndsAGeometricRunOfEitherPlanner) {
  for (const std::string planner : {"idan", "lama"}) {
    const std::string args =
        "run --world geometric --objects 16 --seed 1 --wall-time-limit 2 "
        "--planner " +
        planner;
    const auto r = tamp::test::runTamp(args);
    ASSERT_EQ(r.exit_code, 5) << args << "\n" << r.err;
    const auto record = nlohmann::json::parse(r.out);
    EXPECT_EQ(record["status"], "time_limit") << args;
    EXPECT_LT(record["tp_time_s"].get<double>(), 60.0) << "task planning had time left";
  }
}

TEST(CliLimitsGeometric, AnIsolatedSweepHoldsEachRunToTheWallTimeLimit) {
  const auto r = tamp::test::runTamp(
      "compare --isolate --world geometric --objects 16 --seeds 1 --planners idan "
      "--wall-time-limit 2 --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = tamp::test::parseJsonLines(r.out);
  ASSERT_EQ(records.size(), 1u) << r.out;
  EXPECT_EQ(records[0]["status"], "time_limit") << records[0].dump();
  EXPECT_EQ(records[0]["error"], "") << "ended by its own limit, not killed";
  EXPECT_EQ(records[0]["planner_options"]["wall_time_limit_s"], "2");
}

}  // namespace
