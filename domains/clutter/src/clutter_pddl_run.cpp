// The PDDL baseline on the clutter domain: its planner names, and pddl::runPddlTamp with the
// clutter problem writer and action binding on the backend TMP-IDAN runs on.
#include "tamp/common/stopwatch.h"
#include "tamp/domains/clutter/clutter_action_binding.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/loop_records.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_tamp_loop.h"
#include "tamp/pddl/reachable_states.h"
#include "tamp/pddl/search/search_factory.h"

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

std::string PddlPlannerConfig::name() const {
  std::string n = pddl::plannerName(pddl::findSearch(search), heuristic);
  if (encoding != "counts") n += "@" + encoding;
  if (relevant_only) n += "+rel";
  return n;
}

std::optional<PddlPlannerConfig> parsePddlPlannerName(const std::string& name) {
  PddlPlannerConfig c;
  std::string base = name;
  if (base.size() > 4 && base.substr(base.size() - 4) == "+rel") {
    c.relevant_only = true;
    base.resize(base.size() - 4);
  }
  if (const auto at = base.find('@'); at != std::string::npos) {
    c.encoding = base.substr(at + 1);
    base = base.substr(0, at);
    if (c.encoding != "conditional" && c.encoding != "counts" && c.encoding != "chain")
      return std::nullopt;
  }
  // A search that fixes its heuristic is named alone ("ucs"); any other is "search-heuristic".
  if (const pddl::SearchEntry* s = pddl::lookupSearch(base); s && !s->fixed_heuristic.empty()) {
    c.search = base;
    c.heuristic = std::string(s->fixed_heuristic);
    return c;
  }
  const auto dash = base.find('-');
  if (dash == std::string::npos) return std::nullopt;
  c.search = base.substr(0, dash);
  c.heuristic = base.substr(dash + 1);
  const pddl::SearchEntry* s = pddl::lookupSearch(c.search);
  if (!s || !s->fixed_heuristic.empty() || !pddl::lookupHeuristic(c.heuristic)) return std::nullopt;
  return c;
}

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

  pddl::PddlTampConfig loop;
  loop.solve = planner.solveConfig();
  loop.time_limit_s = planner.time_limit_s;
  loop.deadline = config.deadline;
  loop.memory_bytes = config.memory_bytes;
  loop.max_replans = planner.max_replans;
  loop.on_plan = planObserver(config.observer);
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
  if (problem.world == WorldKind::kGeometric)
    r.planner_options["motion_planner"] = config.motion_planner;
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
