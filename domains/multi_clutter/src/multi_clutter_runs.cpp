#include "tamp/domains/multi_clutter/multi_clutter_runs.h"

#include <deque>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/domains/multi_clutter/geometric_grasp_angles.h"
#include "tamp/domains/multi_clutter/geometric_multi_clutter_motion_planner.h"
#include "tamp/domains/multi_clutter/multi_clutter_action_binding.h"
#include "tamp/domains/multi_clutter/multi_clutter_idan_interface.h"
#include "tamp/domains/multi_clutter/multi_clutter_problem_writer.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"
#include "tamp/domains/observed_tmp_interface.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_decomposition.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::domains::multi_clutter {
namespace {

constexpr const char* kAllocSuffix = "+alloc";

clutter::FailureModel failureModel(const MultiClutterRunConfig& c) {
  return c.failures ? c.failure_model : clutter::FailureModel::none();
}

// The utility allocation of the instance's targets and its decomposition over the blocking
// closures (what the world makes each robot re-arrange), with the seconds each part took:
// obstacle identification is knowledge-base work, allocation and decomposition the planner's.
struct PlannedAllocation {
  idan::Allocation allocation;
  std::vector<std::size_t> subtasks;           // by task
  std::vector<std::size_t> subtasks_of_robot;  // by robot
  double identification_s = 0, allocation_s = 0;
};

PlannedAllocation planAllocation(const MultiClutterInstance& instance) {
  PlannedAllocation p;
  idan::AllocationProblem problem;
  timed(p.identification_s, [&] { problem = instance.allocationProblem(); });
  timed(p.allocation_s, [&] {
    p.allocation = idan::allocateTasks(problem, instance.scene().seed);
    std::vector<std::vector<std::optional<std::vector<idan::AllocationObject>>>> closures(
        instance.numRobots(),
        std::vector<std::optional<std::vector<idan::AllocationObject>>>(instance.numTasks()));
    for (const idan::AllocationStep& s : p.allocation.steps) {
      const auto closure =
          instance.blockingClosure(static_cast<RobotId>(s.robot), instance.target(s.task));
      closures[s.robot][s.task] =
          std::vector<idan::AllocationObject>(closure->begin(), closure->end());
    }
    const idan::TaskDecomposition d = idan::decomposeTasks(p.allocation, closures);
    p.subtasks.assign(instance.numTasks(), 0);
    p.subtasks_of_robot.assign(instance.numRobots(), 0);
    for (std::size_t r = 0; r < d.by_robot.size(); ++r)
      for (const auto& task : d.by_robot[r]) {
        p.subtasks[task.task] = task.subtasks.size();
        p.subtasks_of_robot[r] += task.subtasks.size();
      }
  });
  return p;
}

// The world and motion planner of the configuration's world kind.
struct Backend {
  // What the geometric world and planner refer to; declared first, destroyed last.
  std::unique_ptr<GeometricMultiClutterScene> scene;
  std::unique_ptr<std::vector<RobotMotionStats>> stats;
  std::unique_ptr<MultiClutterWorld> world;
  std::unique_ptr<MultiClutterMotionPlanner> motion;
};

Backend makeBackend(const MultiClutterInstance& instance, const MultiClutterRunConfig& config) {
  Backend b;
  if (config.world == WorldKind::kSymbolic) {
    b.world = std::make_unique<SymbolicMultiClutterWorld>(instance, failureModel(config),
                                                          instance.scene().seed);
    b.motion = std::make_unique<SymbolicMultiClutterMotionPlanner>(instance.numRobots(),
                                                                   config.candidates);
    return b;
  }
  GeometricMultiClutterOptions geometry;
  geometry.robots_dir = config.robots_dir;
  b.scene = std::make_unique<GeometricMultiClutterScene>(
      makeGeometricMultiClutterScene(instance.scene(), geometry));
  b.stats = std::make_unique<std::vector<RobotMotionStats>>(instance.numRobots());
  GeometricMultiClutterWorldOptions options;
  options.time_limit = config.motion_time_limit_s;
  options.deadline = config.deadline;
  options.steady_contacts = config.steady_contacts;
  auto world = std::make_unique<GeometricMultiClutterWorld>(
      instance, *b.scene, failureModel(config), instance.scene().seed, *b.stats, options);
  b.motion =
      std::make_unique<GeometricMultiClutterMotionPlanner>(*world, *b.stats, config.candidates);
  b.world = std::move(world);
  return b;
}

RunRecord baseRecord(const MultiClutterInstance& instance, const MultiClutterRunConfig& config,
                     const std::string& planner) {
  RunRecord r;
  r.domain = "multi_clutter";
  r.planner = planner;
  r.world = config.world;
  r.objects = instance.numObjects();
  r.seed = instance.scene().seed;
  r.failures = config.failures;
  r.planner_options = {{"targets", std::to_string(instance.numTasks())},
                       {"time_limit_s", std::to_string(config.time_limit_s)},
                       {"candidates", std::to_string(config.candidates)}};
  if (config.world == WorldKind::kGeometric) {
    // The skills' OMPL planner, geometry's default (--motion-planner does not reach them).
    r.planner_options["motion_planner"] = "RRTConnect";
    r.planner_options["motion_time_limit_s"] = std::to_string(config.motion_time_limit_s);
    r.planner_options["contacts"] = config.steady_contacts ? "steady" : "bullet";
  }
  return r;
}

// The run's observer told every execution of `world` and, in the geometric world, every state
// its paths bring the robots to.
void observe(MultiClutterWorld& world, RunObserver* observer) {
  if (!observer) return;
  world.observeExecutions([&world, observer](const Primitive& p, bool succeeded) {
    observer->afterExecution(traceStepOf(world, p, succeeded));
  });
  if (auto* geometric = dynamic_cast<GeometricMultiClutterWorld*>(&world))
    geometric->observeWaypoints([observer](const geometry::Simulator& sim) {
      observer->afterWaypoint(traceWaypointOf(sim));
    });
}

// The world's side of the figures, shared by both planners.
void finishRun(MultiClutterRun& run, const MultiClutterInstance& instance,
               const MultiClutterWorld& world, const MultiClutterMotionPlanner& motion,
               const MultiClutterKnowledgeBase& kb, const Stopwatch& wall) {
  const MultiClutterState& state = world.state();
  run.targets = instance.numTasks();
  run.retrieved_by.assign(instance.numTasks(), std::nullopt);
  for (std::size_t t = 0; t < instance.numTasks(); ++t) {
    const Location l = state.location(instance.target(t));
    if (l.kind != Location::Kind::kTable) run.retrieved_by[t] = l.robot;
  }
  run.robots.resize(instance.numRobots());
  for (RobotId r = 0; r < instance.numRobots(); ++r) {
    RobotFigures& f = run.robots[r];
    f.robot = instance.scene().robots[r].name;
    f.mp_time_s = motion.seconds(r);
    f.mp_attempts = motion.attempts(r);
    f.executions = world.executions(r);
    f.execution_failures = world.failures(r);
    f.objects_rearranged = state.rearrangedBy(r);
    for (std::size_t t = 0; t < instance.numTasks(); ++t)
      if (run.retrieved_by[t] == r) ++f.targets_retrieved;
    f.tp_time_s = f.tp_graph_s + f.tp_search_s + f.tp_grounding_s + f.kb_time_s;
  }
  RunRecord& rec = run.record;
  rec.mp_time_s = motion.totalSeconds(instance.numRobots());
  rec.mp_attempts = motion.totalAttempts(instance.numRobots());
  // The grasp angles the instance's motion plans found (before the run, the same for every
  // planner) are motion planning of each robot and time of the run.
  if (const auto& given = instance.givenAngles())
    for (RobotId r = 0; r < instance.numRobots(); ++r) {
      run.robots[r].mp_time_s += given->seconds[r];
      run.robots[r].mp_attempts += static_cast<std::size_t>(given->plan_attempts[r]);
      rec.mp_time_s += given->seconds[r];
      rec.mp_attempts += static_cast<std::size_t>(given->plan_attempts[r]);
      rec.wall_time_s += given->seconds[r];
    }
  rec.executions = world.executions();
  rec.execution_failures = world.failures();
  rec.objects_rearranged = state.objectsRearranged();
  rec.learned_blockers = kb.learnedBlockers();
  rec.no_motion_noted = kb.noMotionNoted();
  rec.dropped_blockers = kb.droppedBlockers();
  run.learned_from_executions = kb.learnedFromExecutions();
  rec.peak_memory_mb = peakMemoryMb();
  rec.wall_time_s += wall.seconds();
  run.final_locations = state.locations();
  if (const auto* g = dynamic_cast<const GeometricMultiClutterWorld*>(&world)) {
    GeometricChecks& checks = run.geometric.emplace();
    checks.robot_contacts = g->robotContacts();
    checks.first_contact = g->firstRobotContact();
    checks.lost = g->lost();
    rec.mp_failures = g->failureCauses();
    checks.grasps_without_way_in =
        static_cast<const GeometricMultiClutterMotionPlanner&>(motion).graspsWithoutWayIn();
  }
}

void useAllocation(MultiClutterRun& run, PlannedAllocation planned,
                   const MultiClutterInstance& instance) {
  run.robots.resize(instance.numRobots());
  for (const idan::AllocationStep& s : planned.allocation.steps)
    run.robots[s.robot].tasks.push_back(instance.target(s.task));
  for (RobotId r = 0; r < instance.numRobots(); ++r)
    run.robots[r].subtasks_planned = planned.subtasks_of_robot[r];
  std::size_t total = 0;
  for (std::size_t n : planned.subtasks) total += n;
  run.record.blocking_set_size = total;
  run.subtasks = std::move(planned.subtasks);
  run.allocation = std::move(planned.allocation);
}

// The robots that try an allotted task, in turn: the allotted one, then, when it finds no way to
// the target that re-arranging can open (no feasible transition left), each other robot that
// reaches the target takes the task over. Run-time knowledge of the motion level: the
// allocation stays the utility's.
std::vector<RobotId> robotsToTry(const MultiClutterKnowledgeBase& kb,
                                 const idan::AllocationStep& step) {
  const MultiClutterInstance& instance = kb.instance();
  std::vector<RobotId> robots{static_cast<RobotId>(step.robot)};
  for (RobotId q = 0; q < instance.numRobots(); ++q)
    if (q != step.robot && instance.reachable(q, instance.target(step.task))) robots.push_back(q);
  return robots;
}

// TMP-IDAN's run on `world` and `motion`; `wall` started with the run (building the world
// included).
MultiClutterRun idanRun(const MultiClutterInstance& instance, const MultiClutterRunConfig& config,
                        MultiClutterWorld& world, MultiClutterMotionPlanner& motion,
                        const Stopwatch& wall);
MultiClutterRun pddlRun(const MultiClutterInstance& instance, const MultiClutterRunConfig& config,
                        const MultiClutterPddlPlanner& planner, MultiClutterWorld& world,
                        MultiClutterMotionPlanner& motion, const Stopwatch& wall);

// The allotted tasks, in allocation order. A task for which no robot found a feasible transition
// waits behind the others and is tried again after them: what stops it may be another task's
// target (never re-arranged, only retrieved) or leave with the others' re-arrangements. It waits
// again only when the configuration changed since it last waited; objects only leave the table,
// so this ends.
class TaskQueue {
 public:
  explicit TaskQueue(const std::vector<idan::AllocationStep>& steps)
      : pending_(steps.begin(), steps.end()) {}
  bool empty() const { return pending_.empty(); }
  idan::AllocationStep next() {
    const idan::AllocationStep step = pending_.front();
    pending_.pop_front();
    return step;
  }
  /// `step` found no feasible transition, ending in `configuration`: true when it waits behind
  /// the others (false: its end is the run's).
  bool wait(const idan::AllocationStep& step, std::uint64_t configuration) {
    if (pending_.empty()) return false;
    const auto [at, first] = waited_at_.try_emplace(step.task, configuration);
    if (!first) {
      if (at->second == configuration) return false;
      at->second = configuration;
    }
    pending_.push_back(step);
    ++waits_;
    return true;
  }
  std::size_t waits() const { return waits_; }
  /// `step` is tried again first, after other robots cleared some of its way: true when fewer
  /// objects stand on the table (`on_table`) than when it was last tried again (objects only
  /// leave the table, so this ends).
  bool again(const idan::AllocationStep& step, std::size_t on_table) {
    const auto [at, first] = again_at_.try_emplace(step.task, on_table);
    if (!first) {
      if (at->second <= on_table) return false;
      at->second = on_table;
    }
    pending_.push_front(step);
    return true;
  }

 private:
  std::deque<idan::AllocationStep> pending_;
  std::map<std::size_t, std::uint64_t> waited_at_;  // by task
  std::map<std::size_t, std::size_t> again_at_;     // by task: objects on the table then
  std::size_t waits_ = 0;
};

// Objects of robot r's way to `target` it is believed to have no way in to now (what the motion
// level found in the way cannot leave before them, or nothing movable is), as (r, object).
using Locked = std::vector<std::pair<RobotId, ObjectId>>;
void noteLocked(const MultiClutterKnowledgeBase& kb, RobotId r, ObjectId target, Locked& locked) {
  for (ObjectId o : kb.blockingSet(r, target))
    if (kb.noWayIn(r, o) && !kb.instance().isTarget(o)) locked.emplace_back(r, o);
}

// Who clears what for the others: for each locked object still on the table, each other robot
// that reaches it and is not believed without a way in to it, as (robot, object).
Locked helpersFor(const MultiClutterKnowledgeBase& kb, const Locked& locked) {
  Locked helpers;
  for (const auto& [r, o] : locked) {
    if (!kb.state().onTable(o)) continue;
    for (RobotId q = 0; q < kb.instance().numRobots(); ++q)
      if (q != r && kb.instance().reachable(q, o) && !kb.noWayIn(q, o) &&
          std::find(helpers.begin(), helpers.end(), std::pair{q, o}) == helpers.end())
        helpers.emplace_back(q, o);
  }
  return helpers;
}

std::size_t objectsOnTable(const MultiClutterState& state) {
  std::size_t n = 0;
  for (ObjectId o = 0; o < state.instance().numObjects(); ++o) n += state.onTable(o) ? 1 : 0;
  return n;
}

}  // namespace

std::string MultiClutterPddlPlanner::name() const {
  return pddl::plannerName(pddl::findSearch(pddl.search), pddl.heuristic) +
         (allocate ? kAllocSuffix : "");
}

std::optional<MultiClutterPddlPlanner> parseMultiClutterPddlPlanner(const std::string& name) {
  MultiClutterPddlPlanner p;
  std::string base = name;
  const std::string suffix = kAllocSuffix;
  if (base.size() > suffix.size() && base.ends_with(suffix)) {
    p.allocate = true;
    base.resize(base.size() - suffix.size());
  }
  // One encoding, all objects: no `@encoding`, no `+rel`.
  if (base.find('@') != std::string::npos || base.find('+') != std::string::npos)
    return std::nullopt;
  auto config = clutter::parsePddlPlannerName(base);
  if (!config) return std::nullopt;
  p.pddl = *config;
  return p;
}

MultiClutterInstance makeMultiClutterInstance(const MultiClutterRunConfig& config) {
  MultiClutterScene plane = generateMultiClutterScene(config.scene);
  if (config.world != WorldKind::kGeometric || !config.plan_grasp_angles)
    return MultiClutterInstance(std::move(plane));
  GeometricMultiClutterOptions geometry;
  geometry.robots_dir = config.robots_dir;
  GraspAnglePlanning planning;
  planning.time_limit = config.motion_time_limit_s;
  GivenGraspAngles angles =
      planGraspAngles(plane, makeGeometricMultiClutterScene(plane, geometry), planning);
  return MultiClutterInstance(std::move(plane), std::move(angles));
}

std::string defaultMultiClutterGraphSpec() {
  return common::domainsDir() + "/multi_clutter/multi_clutter.graph.yaml";
}

MultiClutterRun runMultiClutterIdan(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config) {
  const Stopwatch wall;
  Backend backend = makeBackend(instance, config);
  return idanRun(instance, config, *backend.world, *backend.motion, wall);
}

MultiClutterRun runMultiClutterIdan(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config, MultiClutterWorld& world,
                                    MultiClutterMotionPlanner& motion) {
  return idanRun(instance, config, world, motion, Stopwatch());
}

MultiClutterRun runMultiClutterPddl(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config,
                                    const MultiClutterPddlPlanner& planner) {
  const Stopwatch wall;
  Backend backend = makeBackend(instance, config);
  return pddlRun(instance, config, planner, *backend.world, *backend.motion, wall);
}

MultiClutterRun runMultiClutterPddl(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config,
                                    const MultiClutterPddlPlanner& planner,
                                    MultiClutterWorld& world, MultiClutterMotionPlanner& motion) {
  return pddlRun(instance, config, planner, world, motion, Stopwatch());
}

namespace {

MultiClutterRun idanRun(const MultiClutterInstance& instance, const MultiClutterRunConfig& config,
                        MultiClutterWorld& world, MultiClutterMotionPlanner& motion,
                        const Stopwatch& wall) {
  MultiClutterRun run;
  run.record = baseRecord(instance, config, "idan");
  run.record.planner_options["depth_limit"] = std::to_string(config.depth_limit);
  const auto graph = idan::loadGraphSpec(config.graph_spec.empty() ? defaultMultiClutterGraphSpec()
                                                                   : config.graph_spec);
  observe(world, config.observer);
  MultiClutterKnowledgeBase kb(instance);
  kb.learnFromExecutions(world);
  PlannedAllocation planned = planAllocation(instance);
  const double identification_s = planned.identification_s, allocation_s = planned.allocation_s;
  const idan::Allocation allocation = planned.allocation;
  useAllocation(run, std::move(planned), instance);

  std::vector<std::unique_ptr<MultiClutterIdanInterface>> interfaces;
  for (RobotId r = 0; r < instance.numRobots(); ++r)
    interfaces.push_back(std::make_unique<MultiClutterIdanInterface>(world, kb, motion, r));
  RunStatus status = allocation.unallocated.empty() ? RunStatus::kSolved : RunStatus::kUnsolvable;
  double core_s = identification_s + allocation_s;  // TP so far, the interfaces' KB time aside
  // One network of robot r on the task: the robot takes its next task once this one is done.
  // Nothing when the time limit is used up before it starts.
  const auto runNetwork = [&](RobotId r, ObjectId target,
                              bool store = false) -> std::optional<idan::TmpIdanResult> {
    double others_kb = 0;
    for (RobotId q = 0; q < interfaces.size(); ++q)
      if (q != r) others_kb += interfaces[q]->knowledgeBaseSeconds();
    const double left = config.time_limit_s - core_s - others_kb;
    if ((config.time_limit_s > 0 && left <= 0) || config.deadline.expired()) return std::nullopt;
    interfaces[r]->setTarget(target, store);
    idan::TaskPlannerOptions options;
    options.depth_limit = config.depth_limit;
    idan::TaskPlanner planner(graph, options);
    ObservedTmpInterface observed(*interfaces[r], config.observer);
    const idan::TmpIdanResult res =
        idan::runTmpIdan(planner, observed, config.time_limit_s > 0 ? left : 0.0, config.deadline,
                         config.memory_bytes);
    if (config.observer)
      config.observer->atNetworkEnd(planner.network(), instance.scene().robots[r].name +
                                                           (store ? ": clear " : ": ") +
                                                           instance.scene().objects[target].name);
    RobotFigures& f = run.robots[r];
    f.depth += res.depth;
    f.retry_graphs += res.retry_graphs;
    f.tp_graph_s += res.graph_seconds;
    f.tp_search_s += res.search_seconds;
    core_s += res.graph_seconds + res.search_seconds;
    run.record.depth += res.depth;
    run.record.retry_graphs += res.retry_graphs;
    run.record.hyperarcs_evaluated += res.transitions_requested;
    run.record.tp_graph_s += res.graph_seconds;
    run.record.tp_search_s += res.search_seconds;
    return res;
  };
  // A network's end that is the run's: a limit.
  const auto limitOf = [](const std::optional<idan::TmpIdanResult>& res) {
    if (!res) return std::optional(RunStatus::kTimeLimit);
    if (res->memory_limit_reached) return std::optional(RunStatus::kMemoryLimit);
    if (res->time_limit_reached) return std::optional(RunStatus::kTimeLimit);
    return std::optional<RunStatus>();
  };
  // Other robots clear what robots locked for a task: true when the table changed.
  const auto clearForOthers = [&](const Locked& locked) -> std::optional<bool> {
    const std::uint64_t before = kb.configuration();
    for (const auto& [q, o] : helpersFor(kb, locked)) {
      if (!kb.state().onTable(o)) continue;
      ++run.clearing_subtasks;
      const auto res = runNetwork(q, o, /*store=*/true);
      if (const auto limit = limitOf(res)) {
        status = *limit;
        return std::nullopt;
      }
      if (!kb.state().onTable(o)) ++run.cleared_for_others;
    }
    return kb.configuration() != before;
  };
  bool ended = false;  // a network ended the run
  TaskQueue tasks(allocation.steps);
  while (!tasks.empty()) {
    const idan::AllocationStep step = tasks.next();
    const ObjectId target = instance.target(step.task);
    const std::vector<RobotId> robots = robotsToTry(kb, step);
    Locked locked;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const auto res = runNetwork(robots[k], target);
      ended = true;
      if (const auto limit = limitOf(res)) {
        status = *limit;
      } else if (res->status == idan::NetworkStatus::kNoFeasibleTransition) {
        noteLocked(kb, robots[k], target, locked);
        if (k + 1 < robots.size()) {
          ++run.tasks_taken_over;
          continue;
        }
        const auto cleared = clearForOthers(locked);
        if (!cleared) break;
        if ((*cleared && tasks.again(step, objectsOnTable(kb.state()))) ||
            tasks.wait(step, kb.configuration()))
          ended = false;
        else
          status = runStatusOf(res->status);
      } else if (res->status != idan::NetworkStatus::kSolved) {
        status = runStatusOf(res->status);
      } else {
        ended = false;
      }
      break;
    }
    if (ended) break;
  }
  run.tasks_waited = tasks.waits();
  // Allocation and decomposition are the task planner's offline part; identifying the obstacles
  // reads the scene, as grounding the hyper-arcs does: knowledge-base work.
  run.record.tp_graph_s += allocation_s;
  run.record.kb_time_s = identification_s;
  for (RobotId r = 0; r < instance.numRobots(); ++r) {
    run.robots[r].kb_time_s = interfaces[r]->knowledgeBaseSeconds();
    run.record.kb_time_s += interfaces[r]->knowledgeBaseSeconds();
  }
  finishTaskPlanning(run.record);
  run.record.status = status;
  finishRun(run, instance, world, motion, kb, wall);
  if (status == RunStatus::kSolved && !world.state().allTargetsGrasped())
    throw std::logic_error("multi_clutter: every network was solved but a target is on the table");
  return run;
}

MultiClutterRun pddlRun(const MultiClutterInstance& instance, const MultiClutterRunConfig& config,
                        const MultiClutterPddlPlanner& planner, MultiClutterWorld& world,
                        MultiClutterMotionPlanner& motion, const Stopwatch& wall) {
  MultiClutterRun run;
  run.record = baseRecord(instance, config, planner.name());
  run.record.planner_options["search"] = planner.pddl.search;
  run.record.planner_options["heuristic"] = planner.pddl.heuristic;
  run.record.planner_options["allocation"] = planner.allocate ? "utility" : "search";
  observe(world, config.observer);
  MultiClutterKnowledgeBase kb(instance);
  kb.learnFromExecutions(world);
  MultiClutterProblemWriter writer(kb);
  writer.keepProblems(config.problems_written);
  MultiClutterActionBinding binding(writer, instance);
  pddl::PddlTampConfig loop =
      planner.pddl.loopConfig(config.deadline, config.memory_bytes, config.observer);
  // The run's limits, not the planner's: the PDDL loop always has one, "none" is one no run
  // reaches.
  constexpr double kNoLimit = 1e9;
  const double limit = config.time_limit_s > 0 ? config.time_limit_s : kNoLimit;
  loop.time_limit_s = limit;
  loop.max_replans = config.depth_limit;

  RunRecord& rec = run.record;
  rec.status = RunStatus::kSolved;
  double binding_s = 0, allotting_s = 0;
  const auto add = [&](const pddl::PddlTampResult& res, RobotFigures* f) {
    rec.plans += res.plans;
    rec.states_expanded += res.states_expanded;
    rec.states_generated += res.states_generated;
    rec.states_registered += res.states_registered;
    rec.tp_grounding_s += res.grounding_seconds;
    rec.tp_search_s += res.search_seconds;
    binding_s += res.binding_seconds;
    if (f) {
      f->tp_grounding_s += res.grounding_seconds;
      f->tp_search_s += res.search_seconds;
      f->kb_time_s += res.binding_seconds;
    }
    if (res.status != pddl::PddlTampStatus::kSolved) rec.status = runStatusOf(res.status);
  };
  if (!planner.allocate) {
    add(pddl::runPddlTamp<Primitive>(world, motion, kb, writer, binding, loop), nullptr);
  } else {
    PlannedAllocation planned = planAllocation(instance);
    allotting_s = planned.allocation_s;
    binding_s += planned.identification_s;
    const idan::Allocation allocation = planned.allocation;
    useAllocation(run, std::move(planned), instance);
    // One focused loop: robot r's problem with `goal` (grasped), from the knowledge base's
    // picture; nothing when the run's time is used up before it starts.
    const auto focused = [&](RobotId r, ObjectId goal) -> std::optional<pddl::PddlTampResult> {
      const double used = rec.tp_grounding_s + rec.tp_search_s + binding_s + allotting_s;
      if (used >= limit) {
        rec.status = RunStatus::kTimeLimit;
        return std::nullopt;
      }
      loop.time_limit_s = limit - used;
      writer.focus(r, {goal});
      const double kb_before = writer.knowledgeBaseSeconds();
      pddl::PddlTampResult res =
          pddl::runPddlTamp<Primitive>(world, motion, kb, writer, binding, loop);
      // The writer's reads of the knowledge base are KB work, not grounding.
      const double kb_read = writer.knowledgeBaseSeconds() - kb_before;
      res.grounding_seconds -= kb_read;
      run.robots[r].kb_time_s += kb_read;
      return res;
    };
    // No motion left for this robot (or, its reach of the goal believed gone, no plan).
    const auto stopped = [](const pddl::PddlTampResult& res) {
      return res.status == pddl::PddlTampStatus::kNoFeasibleTransition ||
             res.status == pddl::PddlTampStatus::kUnsolvable;
    };
    // Other robots clear what robots locked for a task, as TMP-IDAN's do (the goal: the object
    // grasped, as a task's target): true when the table changed; nothing when the run ended.
    const auto clearForOthers = [&](const Locked& locked) -> std::optional<bool> {
      const std::uint64_t before = kb.configuration();
      for (const auto& [q, o] : helpersFor(kb, locked)) {
        if (!kb.state().onTable(o)) continue;
        ++run.clearing_subtasks;
        auto res = focused(q, o);
        if (!res) return std::nullopt;
        if (stopped(*res)) res->status = pddl::PddlTampStatus::kSolved;
        add(*res, &run.robots[q]);
        if (rec.status != RunStatus::kSolved) return std::nullopt;
        if (!kb.state().onTable(o)) ++run.cleared_for_others;
      }
      return kb.configuration() != before;
    };
    TaskQueue tasks(allocation.steps);
    while (!tasks.empty()) {
      const idan::AllocationStep step = tasks.next();
      const ObjectId target = instance.target(step.task);
      const std::vector<RobotId> robots = robotsToTry(kb, step);
      Locked locked;
      for (std::size_t k = 0; k < robots.size(); ++k) {
        auto res = focused(robots[k], target);
        if (!res) break;
        RobotFigures& f = run.robots[robots[k]];
        if (!stopped(*res)) {
          add(*res, &f);
          break;
        }
        // This loop's figures count, its end does not: the next robot takes the task over, or,
        // with no robot left, other robots clear what was locked and the task is tried again,
        // or waits behind the others, as TMP-IDAN's.
        noteLocked(kb, robots[k], target, locked);
        const pddl::PddlTampStatus end = res->status;
        res->status = pddl::PddlTampStatus::kSolved;
        add(*res, &f);
        if (k + 1 < robots.size()) {
          ++run.tasks_taken_over;
          continue;
        }
        const auto cleared = clearForOthers(locked);
        if (!cleared) break;
        if (!(*cleared && tasks.again(step, objectsOnTable(kb.state()))) &&
            !tasks.wait(step, kb.configuration()))
          rec.status = runStatusOf(end);
        break;
      }
      if (rec.status != RunStatus::kSolved) break;
    }
    run.tasks_waited = tasks.waits();
    // A task no robot can do leaves the run unsolved, after the allotted ones were done (as
    // TMP-IDAN's): only a loop that ended the run stops the tasks after it.
    if (rec.status == RunStatus::kSolved && !allocation.unallocated.empty())
      rec.status = RunStatus::kUnsolvable;
  }
  rec.replans = rec.plans > 0 ? rec.plans - 1 : 0;
  rec.kb_time_s = writer.knowledgeBaseSeconds() + binding_s;
  // Allotting is planning work; the writer's reads of the knowledge base are not (the focused
  // loops took them out per problem above).
  rec.tp_grounding_s += allotting_s;
  if (!planner.allocate) rec.tp_grounding_s -= writer.knowledgeBaseSeconds();
  finishTaskPlanning(rec);
  finishRun(run, instance, world, motion, kb, wall);
  if (rec.status == RunStatus::kSolved && !world.state().allTargetsGrasped())
    throw std::logic_error("multi_clutter: the PDDL loop ended solved with a target on the table");
  return run;
}

}  // namespace

RunRecord recordOf(const MultiClutterRun& run, const MultiClutterInstance& instance) {
  nlohmann::ordered_json j;
  const auto& scene = instance.scene();
  j["targets"] = run.targets;
  j["tasks_taken_over"] = run.tasks_taken_over;
  j["tasks_waited"] = run.tasks_waited;
  j["clearing_subtasks"] = run.clearing_subtasks;
  j["cleared_for_others"] = run.cleared_for_others;
  j["learned_from_executions"] = run.learned_from_executions;
  nlohmann::ordered_json allocation;
  allocation["method"] = run.allocation ? "utility" : "search";
  allocation["combined_utility"] =
      run.allocation ? nlohmann::ordered_json(run.allocation->combined_utility) : nullptr;
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  const auto robotName = [&](std::optional<std::size_t> r) {
    return r ? nlohmann::ordered_json(scene.robots[*r].name) : nlohmann::ordered_json(nullptr);
  };
  const auto addTask = [&](std::size_t t, const idan::AllocationStep* s) {
    nlohmann::ordered_json e;
    e["task"] = t;
    e["target"] = scene.objects[instance.target(t)].name;
    e["robot"] = s ? robotName(s->robot) : nlohmann::ordered_json(nullptr);
    e["obstacles"] = s ? nlohmann::ordered_json(s->obstacles) : nullptr;
    e["intra"] = s ? nlohmann::ordered_json(s->intra) : nullptr;
    e["inter"] = s ? nlohmann::ordered_json(s->inter) : nullptr;
    e["o_c"] = s ? nlohmann::ordered_json(s->o_c) : nullptr;
    e["utility"] = s ? nlohmann::ordered_json(s->utility) : nullptr;
    e["tied"] = s ? nlohmann::ordered_json(s->tied) : nullptr;
    e["random_choice"] = s ? nlohmann::ordered_json(s->random_choice) : nullptr;
    e["subtasks"] =
        s && t < run.subtasks.size() ? nlohmann::ordered_json(run.subtasks[t]) : nullptr;
    e["retrieved_by"] = t < run.retrieved_by.size() && run.retrieved_by[t]
                            ? robotName(*run.retrieved_by[t])
                            : nlohmann::ordered_json(nullptr);
    tasks.push_back(e);
  };
  if (run.allocation) {
    for (const idan::AllocationStep& s : run.allocation->steps) addTask(s.task, &s);
    for (std::size_t t : run.allocation->unallocated) addTask(t, nullptr);
  } else {
    for (std::size_t t = 0; t < run.targets; ++t) addTask(t, nullptr);
  }
  allocation["tasks"] = tasks;
  j["allocation"] = allocation;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const RobotFigures& f : run.robots) {
    nlohmann::ordered_json e;
    e["robot"] = f.robot;
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (ObjectId t : f.tasks) names.push_back(scene.objects[t].name);
    e["tasks"] = names;
    e["depth"] = f.depth;
    e["retry_graphs"] = f.retry_graphs;
    e["tp_time_s"] = f.tp_time_s;
    e["tp_graph_s"] = f.tp_graph_s;
    e["tp_search_s"] = f.tp_search_s;
    e["tp_grounding_s"] = f.tp_grounding_s;
    e["kb_time_s"] = f.kb_time_s;
    e["mp_time_s"] = f.mp_time_s;
    e["mp_attempts"] = f.mp_attempts;
    e["executions"] = f.executions;
    e["execution_failures"] = f.execution_failures;
    e["objects_rearranged"] = f.objects_rearranged;
    e["targets_retrieved"] = f.targets_retrieved;
    e["subtasks_planned"] = f.subtasks_planned;
    robots.push_back(e);
  }
  j["robots"] = robots;
  if (run.geometric) {
    nlohmann::ordered_json g;
    g["robot_contacts"] = run.geometric->robot_contacts;
    g["first_contact"] = run.geometric->first_contact.empty()
                             ? nlohmann::ordered_json(nullptr)
                             : nlohmann::ordered_json(run.geometric->first_contact);
    g["objects_lost"] = run.geometric->lost;
    g["grasps_without_way_in"] = run.geometric->grasps_without_way_in;
    j["geometric_checks"] = g;
  }
  nlohmann::ordered_json angles;
  const auto& given = instance.givenAngles();
  angles["source"] = given ? given->source : "plane";
  angles["mp_time_s"] = given ? nlohmann::ordered_json(given->seconds) : nullptr;
  angles["mp_attempts"] = given ? nlohmann::ordered_json(given->plan_attempts) : nullptr;
  j["grasp_angles"] = angles;
  RunRecord r = run.record;
  r.domain_fields = std::move(j);
  return r;
}

void writeJsonLine(std::ostream& out, const MultiClutterRun& run,
                   const MultiClutterInstance& instance) {
  domains::writeJsonLine(out, recordOf(run, instance));
}

}  // namespace tamp::domains::multi_clutter
