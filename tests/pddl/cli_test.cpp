// End-to-end checks of `tamp plan` and `tamp pddl-write`: exit codes, the one-line error, the
// IPC plan text and the JSON object.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace {

using tamp::test::CliRun;
using tamp::test::slurp;

CliRun tamp(const std::string& args) {
  return tamp::test::runTamp(args);
}

std::string data(const std::string& f) {
  return std::string(TAMP_TEST_DATA_DIR) + "/" + f;
}

TEST(Cli, PlanPrintsAValidatedIpcPlan) {
  const CliRun r =
      tamp("plan " + data("blocksworld-domain.pddl") + " " + data("blocksworld-sussman.pddl") +
           " --search astar --heuristic lmcut --time-limit 60 --memory-limit 4G");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n(unstack c a)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; cost = 6 (unit cost), plan length 6, validated"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("bytes per state"), std::string::npos);
}

TEST(Cli, JsonIsOneObjectWithTheStatistics) {
  const CliRun r = tamp("plan " + data("roads-domain.pddl") + " " + data("roads-1.pddl") +
                        " --heuristic ff --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["planner"], "astar-ff");
  EXPECT_EQ(j["cost"], 6);
  EXPECT_EQ(j["plan"].size(), 3u);
  for (const char* k : {"parse_s", "grounding_s", "search_s", "expanded", "generated", "evaluated",
                        "bytes_per_state", "peak_memory_mb", "atoms", "operators"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Cli, BadInputExitsWithThreeAndOneLine) {
  const std::string bad = ::testing::TempDir() + "/bad-domain.pddl";
  std::ofstream(bad) << "(define (domain x)\n  (:requirements :fluents))\n";
  const CliRun r = tamp("plan " + bad + " " + data("blocksworld-sussman.pddl"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, bad +
                       ":2:18: unsupported requirement :fluents; expected one of :strips :typing "
                       ":negative-preconditions :equality :conditional-effects :action-costs "
                       ":disjunctive-preconditions :existential-preconditions "
                       ":universal-preconditions :quantified-preconditions :adl\n");
}

TEST(Cli, UnsolvableExitsWithFour) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/trap-d.pddl")
      << "(define (domain trap) (:requirements :strips :negative-preconditions) (:predicates (p) "
         "(q) (r))"
         " (:action set-p :parameters () :precondition (not (q)) :effect (p))"
         " (:action set-q :parameters () :precondition (r) :effect (q)))";
  std::ofstream(dir + "/trap-p.pddl")
      << "(define (problem t) (:domain trap) (:init (q) (r)) (:goal (p)))";
  const CliRun r =
      tamp("plan " + dir + "/trap-d.pddl " + dir + "/trap-p.pddl --search gbfs --heuristic ff");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("unsolvable"), std::string::npos);
}

TEST(Cli, UndeclaredNegativeConditionWarnsUnlessStrict) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/lenient-d.pddl")
      << "(define (domain lenient) (:requirements :strips) (:predicates (p) (q))\n"
         " (:action set-p :parameters () :precondition (not (q)) :effect (p)))";
  std::ofstream(dir + "/lenient-p.pddl")
      << "(define (problem l) (:domain lenient) (:init) (:goal (p)))";
  const std::string files = dir + "/lenient-d.pddl " + dir + "/lenient-p.pddl";
  const CliRun lenient = tamp("plan " + files);
  EXPECT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_NE(lenient.out.find("\n(set-p)\n"), std::string::npos) << lenient.out;
  EXPECT_EQ(lenient.err, dir +
                             "/lenient-d.pddl:2:47: warning: a negative condition needs the "
                             "requirement :negative-preconditions, which the domain does not "
                             "declare; accepted\n");
  const CliRun strict = tamp("plan " + files + " --strict");
  EXPECT_EQ(strict.exit_code, 3);
  EXPECT_EQ(strict.err, dir +
                            "/lenient-d.pddl:2:47: a negative condition needs the requirement "
                            ":negative-preconditions, which the domain does not declare\n");
}

TEST(Cli, AdlGoalPrintsOnlyTheDomainsActions) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/adl-d.pddl")
      << "(define (domain a) (:requirements :adl) (:types spot) (:predicates (at ?s - spot))"
         " (:action go :parameters (?s - spot) :precondition (not (at ?s)) :effect (at ?s)))";
  std::ofstream(dir + "/adl-p.pddl")
      << "(define (problem a1) (:domain a) (:objects x y - spot) (:init)"
         " (:goal (exists (?s - spot) (at ?s))))";
  const CliRun r = tamp("plan " + dir + "/adl-d.pddl " + dir + "/adl-p.pddl");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("@"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; cost = 1 (unit cost), plan length 1, validated"), std::string::npos)
      << r.out;
}

TEST(Cli, LimitsExitWithFive) {
  const std::string dir = ::testing::TempDir();
  ASSERT_EQ(tamp("pddl-write hanoi --encoding classic --size 12 -o " + dir).exit_code, 0);
  const std::string files = dir + "/hanoi-classic-domain.pddl " + dir + "/hanoi-classic-12-1.pddl";
  // A process is larger than 1K before it starts grounding: grounding ends, not a crash later.
  const CliRun r = tamp("plan " + files + " --heuristic blind --memory-limit 1K");
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_EQ(r.err, "tamp plan: memory limit of 1K reached while grounding\n");
  const CliRun j = tamp("plan " + files + " --memory-limit 1K --json");
  EXPECT_EQ(j.exit_code, 5);
  const auto object = nlohmann::json::parse(j.out);
  EXPECT_EQ(object["status"], "memory_limit");
  EXPECT_EQ(object["phase"], "grounding");
  EXPECT_EQ(tamp("plan " + files + " --memory-limit 4Q").exit_code, 2);
  // A time limit already spent by parsing ends the run while grounding, with the same code.
  const CliRun g = tamp("plan " + files + " --time-limit 0.000000001");
  EXPECT_EQ(g.exit_code, 5);
  EXPECT_NE(g.err.find("time limit"), std::string::npos);
  // A problem of 4 MB takes longer to read than a millisecond: parsing stops, exit 5.
  ASSERT_EQ(tamp("pddl-write clutter --encoding counts --size 4096 -o " + dir).exit_code, 0);
  const CliRun p = tamp("plan " + dir + "/clutter-counts-domain.pddl " + dir +
                        "/clutter-counts-4096-1.pddl --time-limit 0.001 --json");
  EXPECT_EQ(p.exit_code, 5) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out)["phase"], "parsing");
  EXPECT_EQ(p.err.rfind("tamp plan: time limit of 0.001 s reached while parsing (", 0), 0u)
      << p.err;
}

TEST(Cli, PddlWriteWritesFilesThatPlan) {
  const std::string dir = ::testing::TempDir() + "/pw";
  const CliRun w = tamp("pddl-write clutter --encoding counts --size 8 --seed 2 -o " + dir);
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(w.out, dir + "/clutter-counts-domain.pddl\n" + dir + "/clutter-counts-8-2.pddl\n");
  const CliRun r = tamp("plan " + dir + "/clutter-counts-domain.pddl " + dir +
                        "/clutter-counts-8-2.pddl --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "solved");
  EXPECT_EQ(tamp("pddl-write clutter --encoding magic -o " + dir).exit_code, 3);
  // The +rel planners' problem: fewer objects, its own file name; clutter-only options elsewhere
  // are a usage error.
  const CliRun rel =
      tamp("pddl-write clutter --encoding chain --relevant-only --size 32 --seed 1 -o " + dir);
  ASSERT_EQ(rel.exit_code, 0) << rel.err;
  EXPECT_EQ(rel.out, dir + "/clutter-chain-domain.pddl\n" + dir + "/clutter-chain-rel-32-1.pddl\n");
  const CliRun solved = tamp("plan " + dir + "/clutter-chain-domain.pddl " + dir +
                             "/clutter-chain-rel-32-1.pddl --search lama --json");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_EQ(tamp("pddl-write hanoi --relevant-only -o " + dir).exit_code, 2);
}

}  // namespace

namespace {

TEST(Cli, LamaAndWeightedAStarSolveAndValidate) {
  const CliRun lama = tamp("plan " + data("logistics-domain.pddl") + " " +
                           data("logistics-2.pddl") + " --search lama --json");
  ASSERT_EQ(lama.exit_code, 0) << lama.err;
  const auto j = nlohmann::json::parse(lama.out);
  EXPECT_EQ(j["planner"], "lama");
  EXPECT_EQ(j["status"], "solved");
  EXPECT_TRUE(j["plan_valid"]);
  EXPECT_GE(j["cost"].get<int>(), 18);  // optimal: 18
  const CliRun wastar =
      tamp("plan " + data("logistics-domain.pddl") + " " + data("logistics-2.pddl") +
           " --search wastar --weight 3 --heuristic ff");
  ASSERT_EQ(wastar.exit_code, 0) << wastar.err;
  EXPECT_NE(wastar.out.find("; search wastar3-ff: solved"), std::string::npos) << wastar.out;
  const CliRun pref =
      tamp("plan " + data("logistics-domain.pddl") + " " + data("logistics-2.pddl") +
           " --search lazy-gbfs --heuristic ff --preferred");
  ASSERT_EQ(pref.exit_code, 0) << pref.err;
  EXPECT_NE(pref.out.find("; search lazy-gbfs-ff+pref: solved"), std::string::npos) << pref.out;
}

TEST(Cli, BadWeightIsAUsageError) {
  const CliRun r = tamp("plan " + data("logistics-domain.pddl") + " " + data("logistics-2.pddl") +
                        " --search wastar --weight 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
