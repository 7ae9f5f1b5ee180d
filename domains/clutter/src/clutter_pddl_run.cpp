// The PDDL baseline on the clutter domain: pddl::runPddlTamp with the clutter problem writer and
// action binding on the backend TMP-IDAN runs on.
#include "tamp/common/stopwatch.h"
#include "tamp/domains/clutter/clutter_action_binding.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/target_grasp_query.h"
#include "tamp/domains/loop_records.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_tamp_loop.h"
#include "tamp/pddl/reachable_states.h"

namespace tamp::domains::clutter {
namespace {

// Keeps a copy of every problem text the loop asks for (runClutterPddl's problems_written).
class RecordingWriter final : public pddl::TampProblemWriter {
 public:
  RecordingWriter(pddl::TampProblemWriter& writer, std::vector<std::string>* problems)
      : writer_(writer), problems_(problems) {}
  const pddl::Domain& domain() const override { return writer_.domain(); }
  std::string writeProblem() override {
    std::string text = writer_.writeProblem();
    if (problems_) problems_->push_back(text);
    return text;
  }
  bool goalReached() const override { return writer_.goalReached(); }
  double knowledgeBaseSeconds() const override { return writer_.knowledgeBaseSeconds(); }

 private:
  pddl::TampProblemWriter& writer_;
  std::vector<std::string>* problems_;
};

}  // namespace

RunRecord runClutterPddl(const ClutterProblem& problem, const ClutterRunConfig& config,
                         const PddlPlannerConfig& planner, std::vector<Location>* final_locations,
                         std::vector<std::string>* problems_written) {
  const Stopwatch wall;
  const ClutterInstance& instance = problem.instance;
  ClutterBackend backend = makeClutterBackend(problem, backendOptions(config));
  ClutterWorld& world = *backend.world;
  ClutterMotionPlanner& motion_planner = *backend.motion_planner;
  ClutterKnowledgeBase kb(instance);
  ClutterProblemWriter writer(kb, planner.encoding, planner.relevant_only);
  ClutterActionBinding binding(writer);
  // Counting states needs the first problem: it is kept even when the caller does not ask.
  std::vector<std::string> kept;
  if (!problems_written && config.count_states_limit > 0) problems_written = &kept;
  RecordingWriter recording(writer, problems_written);

  pddl::PddlTampConfig loop =
      planner.loopConfig(config.deadline, config.memory_bytes, config.observer);
  TargetGraspQuery target_query(kb, motion_planner, config.target_by_motion);
  loop.ask_motion_level = [&target_query] { return target_query.ask(); };
  const pddl::PddlTampResult result =
      pddl::runPddlTamp(world, motion_planner, kb, recording, binding, loop);

  RunRecord r;
  r.domain = "clutter";
  r.planner = planner.name();
  r.planner_options = {{"search", planner.search},
                       {"heuristic", planner.heuristic},
                       {"encoding", planner.encoding},
                       {"objects_in_problem", planner.relevant_only ? "relevant" : "all"},
                       {"time_limit_s", std::to_string(planner.time_limit_s)},
                       {"candidates", std::to_string(config.candidates)}};
  recordGeometricOptions(problem, config, r);
  r.world = problem.world;
  r.objects = instance.objects.size();
  r.seed = instance.seed;
  r.failures = config.failures;
  recordPddlLoop(result, writer.knowledgeBaseSeconds(), r);
  r.mp_time_s = motion_planner.seconds();
  r.mp_attempts = motion_planner.attempts();
  r.mp_failures = motion_planner.failureCounts();
  r.executions = world.executions();
  r.execution_failures = world.failures();
  r.objects_rearranged = world.state().objectsRearranged();
  recordKnowledge(kb, r);
  r.peak_memory_mb = peakMemoryMb();
  r.wall_time_s = wall.seconds();
  // After the wall clock: enumerating states is the record's measurement, not the run's work.
  if (config.count_states_limit > 0 && !problems_written->empty()) {
    const pddl::Problem first =
        pddl::parseProblem(problems_written->front(), writer.domain(), "kb-problem");
    const auto count =
        pddl::countReachableStates(pddl::ground(writer.domain(), first), config.count_states_limit);
    r.reachable_states = count.value_or(-1);
    r.planner_options["count_states_limit"] = std::to_string(config.count_states_limit);
  }
  if (final_locations) *final_locations = world.state().locations();
  return r;
}

}  // namespace tamp::domains::clutter
