// TMP-IDAN (idan's runTmpIdan) and the PDDL baseline (baseline_pddl's runPddlTamp) on the same
// clutter instances, through one backend: where the two loops executed the very same primitives
// (the same grasps, stores and hand-overs, with the same arms, in the same order, failed
// executions included), they still do. TMP-IDAN's final lift has no PDDL action (the PDDL goal is
// the grasp) and is left out of the comparison.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_action_binding.h"
#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_idan_interface.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains::clutter {
namespace {

// The world of a backend, with a log of every execution: "grasp 3 right_arm", "F ..." on failure.
class RecordingWorld final : public ClutterWorld {
 public:
  explicit RecordingWorld(ClutterWorld& inner) : inner_(inner) {}
  bool execute(const Primitive& p) override {
    const bool done = inner_.execute(p);
    std::ostringstream line;
    line << (done ? "" : "F ") << toString(p.kind) << " " << p.object << " " << toString(p.arm);
    log_.push_back(line.str());
    return done;
  }
  const ClutterState& state() const override { return inner_.state(); }
  std::size_t executions() const override { return inner_.executions(); }
  std::size_t failures() const override { return inner_.failures(); }
  const std::vector<std::string>& log() const { return log_; }

 private:
  ClutterWorld& inner_;
  std::vector<std::string> log_;
};

std::vector<std::string> idanExecutions(const ClutterRunConfig& config) {
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  ClutterBackend backend = makeClutterBackend(problem, backendOptions(config));
  RecordingWorld world(*backend.world);
  ClutterKnowledgeBase kb(problem.instance);
  ClutterIdanInterface tmp(world, kb, *backend.motion_planner);
  const auto result = idan::runTmpIdan(idan::loadGraphSpec(defaultClutterGraphSpec()), tmp);
  EXPECT_EQ(result.status, idan::NetworkStatus::kSolved);
  std::vector<std::string> log;
  for (const std::string& line : world.log())
    if (line.find("lift") == std::string::npos) log.push_back(line);
  return log;
}

std::vector<std::string> pddlExecutions(const ClutterRunConfig& config, const std::string& name) {
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  ClutterBackend backend = makeClutterBackend(problem, backendOptions(config));
  RecordingWorld world(*backend.world);
  ClutterKnowledgeBase kb(problem.instance);
  const PddlPlannerConfig planner = *parsePddlPlannerName(name);
  ClutterProblemWriter writer(kb, planner.encoding, planner.relevant_only);
  ClutterActionBinding binding(writer);
  pddl::PddlTampConfig loop;
  loop.solve = planner.solveConfig();
  loop.time_limit_s = 60;
  const auto result = pddl::runPddlTamp(world, *backend.motion_planner, kb, writer, binding, loop);
  EXPECT_EQ(result.status, pddl::PddlTampStatus::kSolved);
  return world.log();
}

struct Instance {
  std::size_t objects;
  std::uint64_t seed;
};

// Of the instances of 4 to 12 objects with seeds 1 to 8, those on which the two loops execute the
// same primitives, with failures off and on alike. On the others the optimal PDDL plans
// re-arrange the blockers in another order or with the other arm, which is not a defect.
std::vector<Instance> agreeingInstances() {
  std::vector<Instance> out;
  for (std::size_t objects : {4u, 6u})
    for (std::uint64_t seed = 1; seed <= 8; ++seed) out.push_back({objects, seed});
  for (std::uint64_t seed : {1, 3, 4, 6, 8}) out.push_back({8, seed});
  for (std::uint64_t seed : {1, 3, 5, 6, 8}) out.push_back({10, seed});
  for (std::uint64_t seed : {1, 2}) out.push_back({12, seed});
  return out;
}

TEST(ClutterLoops, ExecuteTheSamePrimitivesWhereTheyAgreed) {
  std::size_t failed_executions = 0;
  for (bool failures : {false, true})
    for (const Instance& i : agreeingInstances()) {
      const ClutterRunConfig c = testConfig(i.objects, i.seed, failures);
      const std::vector<std::string> idan = idanExecutions(c);
      ASSERT_FALSE(idan.empty());
      for (const char* planner : {"astar-ff", "astar-lmcut"}) {
        SCOPED_TRACE(std::string(planner) + ", " + std::to_string(i.objects) + " objects, seed " +
                     std::to_string(i.seed) + (failures ? ", failures" : ""));
        EXPECT_EQ(pddlExecutions(c, planner), idan);
      }
      for (const std::string& line : idan) failed_executions += line.rfind("F ", 0) == 0;
    }
  EXPECT_GT(failed_executions, 0u) << "the failure model must have been exercised";
}

// runClutterPddl is the same loop: the record it writes agrees with the composed run above.
TEST(ClutterLoops, RunClutterPddlGoesThroughRunPddlTamp) {
  const ClutterRunConfig c = testConfig(8, 1, true);
  const std::vector<std::string> executed = pddlExecutions(c, "astar-ff");
  const RunRecord r = runClutterPddl(makeClutterProblem(WorldKind::kSymbolic, c.instance), c,
                                     *parsePddlPlannerName("astar-ff"));
  EXPECT_EQ(r.status, RunStatus::kSolved);
  EXPECT_EQ(r.executions, executed.size());
}

}  // namespace
}  // namespace tamp::domains::clutter
