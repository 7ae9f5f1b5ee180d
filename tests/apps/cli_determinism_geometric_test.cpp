// The same command and seed give the same record apart from timings in the geometric world
// (OMPL, Bullet, the failure model all seeded from the run's seed), for both planners on one
// small instance.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "record_difference.h"

namespace {

TEST(CliDeterminismGeometric, OneSmallInstanceRepeatsForBothPlanners) {
  // Seed 4 at 4 objects: solved without a push by both planners in about a second.
  for (const std::string planner : {"idan", "lama"}) {
    const std::string args = "run --world geometric --objects 4 --seed 4 --planner " + planner;
    const auto first = tamp::test::runTamp(args), second = tamp::test::runTamp(args);
    ASSERT_EQ(first.exit_code, 0) << args << "\n" << first.err;
    ASSERT_EQ(second.exit_code, 0) << args << "\n" << second.err;
    const auto a = nlohmann::json::parse(first.out), b = nlohmann::json::parse(second.out);
    EXPECT_GT(a["mp_attempts"].get<int>(), 0) << args;
    EXPECT_EQ(tamp::test::recordDifference(a, b), "") << args;
  }
}

}  // namespace
