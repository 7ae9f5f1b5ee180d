// One instance per seed: the PDDL problem `tamp pddl-write` writes (domains::writePddlProblem) is
// byte for byte the first problem the clutter run's PDDL loop writes for the same seed, size,
// encoding and world.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::domains {
namespace {

std::string firstProblemOfRun(std::size_t objects, std::uint64_t seed, const std::string& name) {
  const clutter::ClutterRunConfig config = clutter::testConfig(objects, seed, false);
  clutter::PddlPlannerConfig planner = *clutter::parsePddlPlannerName(name);
  // The first problem is written before the limit is checked: a tiny limit ends the run there.
  planner.time_limit_s = 1e-9;
  std::vector<std::string> problems;
  clutter::runClutterPddl(clutter::makeClutterProblem(WorldKind::kSymbolic, config.instance),
                          config, planner, nullptr, &problems);
  EXPECT_FALSE(problems.empty()) << name;
  return problems.empty() ? std::string() : problems.front();
}

TEST(PddlProblem, ClutterIsTheFirstProblemOfTheRunOnTheSameSeed) {
  for (const std::string& encoding : pddl_writers::encodingNames("clutter"))
    for (const bool relevant : {false, true})
      for (const auto& [objects, seed] :
           std::vector<std::pair<int, std::uint64_t>>{{6, 1}, {40, 3}, {300, 7}}) {
        const std::string name = "gbfs-ff@" + encoding + (relevant ? "+rel" : "");
        const std::string written =
            writePddlProblem({"clutter", encoding, objects, seed, WorldKind::kSymbolic, relevant});
        EXPECT_EQ(written, firstProblemOfRun(static_cast<std::size_t>(objects), seed, name))
            << name << ", " << objects << " objects, seed " << seed;
      }
}

TEST(PddlProblem, ClutterInstancesDependOnTheSeedAndTheWorld) {
  const std::string one = writePddlProblem({"clutter", "counts", 24, 1});
  EXPECT_EQ(one, writePddlProblem({"clutter", "counts", 24, 1}));
  EXPECT_NE(one, writePddlProblem({"clutter", "counts", 24, 2}));
  // Only the target and its blocking set: fewer objects than the whole table.
  EXPECT_LT(writePddlProblem({"clutter", "counts", 24, 1, WorldKind::kSymbolic, true}).size(),
            one.size());
}

TEST(PddlProblem, MultiClutterIsTheFirstProblemOfTheJointRunOnTheSameSeed) {
  for (const auto& [objects, seed] :
       std::vector<std::pair<int, std::uint64_t>>{{6, 1}, {8, 2}, {64, 3}, {500, 4}}) {
    multi_clutter::MultiClutterRunConfig config;
    config.scene.objects = static_cast<std::size_t>(objects);
    config.scene.seed = seed;
    // The first problem is written before the limit is checked: a tiny limit ends the run there.
    config.time_limit_s = 1e-9;
    std::vector<std::string> problems;
    config.problems_written = &problems;
    multi_clutter::runMultiClutterPddl(multi_clutter::makeMultiClutterInstance(config), config,
                                       *multi_clutter::parseMultiClutterPddlPlanner("gbfs-ff"));
    ASSERT_FALSE(problems.empty()) << objects << " objects, seed " << seed;
    const std::string written = writePddlProblem({"multi_clutter", "conditional", objects, seed});
    EXPECT_EQ(written, problems.front()) << objects << " objects, seed " << seed;
    EXPECT_NE(written, writePddlProblem({"multi_clutter", "conditional", objects, seed + 1}));
  }
  // One object: one target (the default two do not fit).
  EXPECT_NE(writePddlProblem({"multi_clutter", "conditional", 1, 1}).find("(grasped o1)"),
            std::string::npos);
}

TEST(PddlProblem, BadRequestsAreErrors) {
  EXPECT_THROW(writePddlProblem({"clutter", "magic", 8, 1}), pddl::PddlError);
  EXPECT_THROW(writePddlProblem({"chess", "counts", 8, 1}), pddl::PddlError);
  EXPECT_THROW(writePddlProblem({"clutter", "counts", 0, 1}), pddl::PddlError);
}

}  // namespace
}  // namespace tamp::domains
