// The PDDL baseline's TAMP loop on the clutter domain (DESIGN.md, "The PDDL baseline").
#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/planner_configuration.h"

namespace tamp::domains::clutter {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The knowledge base's picture as the PDDL writers take it: objects still on the table or in a
// hand, renumbered; `ids[k]` is the object behind PDDL object o(k+1).
struct SceneFromKb {
  pddl::writers::ClutterScene scene;
  std::vector<ObjectId> ids;
};

SceneFromKb sceneFromKb(const ClutterKnowledgeBase& kb, bool relevant_only) {
  const ClutterState& state = kb.state();
  const ClutterInstance& inst = kb.instance();
  SceneFromKb out;
  std::vector<char> relevant(inst.objects.size(), !relevant_only);
  if (relevant_only) {
    relevant[inst.target] = 1;
    for (ObjectId o : state.currentBlockingSet()) relevant[o] = 1;
  }
  std::vector<int> index(inst.objects.size(), -1);
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    const Location l = state.location(o);
    const bool held = l == Location::kLeftHand || l == Location::kRightHand;
    if ((l == Location::kTable && relevant[o]) || held) {
      index[o] = static_cast<int>(out.ids.size());
      out.ids.push_back(o);
    }
  }
  auto& s = out.scene;
  s.objects = static_cast<int>(out.ids.size());
  s.reach.assign(2, std::vector<bool>(out.ids.size(), false));
  s.held = {-1, -1};
  s.blocks.resize(1);
  for (std::size_t k = 0; k < out.ids.size(); ++k) {
    const ClutterObject& obj = inst.objects[out.ids[k]];
    s.x.push_back(obj.x);
    s.y.push_back(obj.y);
    s.large.push_back(obj.large);
    // The arm TMP-IDAN would ground the pick to: the closest one the KB believes reaches it.
    if (const auto arms = kb.reachingArms(out.ids[k]); !arms.empty())
      s.reach[arms.front() == Arm::kLeft ? 0 : 1][k] = true;
    const Location l = state.location(out.ids[k]);
    if (l == Location::kLeftHand) s.held[0] = static_cast<int>(k);
    if (l == Location::kRightHand) s.held[1] = static_cast<int>(k);
    if (l != Location::kTable) continue;
    for (ObjectId b : inst.blockers[out.ids[k]])
      if (state.location(b) == Location::kTable && index[b] >= 0)
        s.blocks[0].push_back({index[b], static_cast<int>(k)});
  }
  s.targets = {index[inst.target]};
  return out;
}

std::vector<std::string> tokens(const std::string& op_name) {
  std::string text = op_name;
  for (char& c : text)
    if (c == '(' || c == ')') c = ' ';
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

// The world primitive a ground action stands for; nothing for bookkeeping actions (release,
// check) that only update counters of the encoding.
std::optional<Primitive> primitiveOf(const std::string& op_name, const SceneFromKb& scene) {
  const auto t = tokens(op_name);
  auto object = [&](const std::string& name) {
    const int k = std::stoi(name.substr(1)) - 1;  // writers name objects o1, o2, ...
    return scene.ids.at(static_cast<std::size_t>(k));
  };
  auto arm = [](const std::string& name) { return name == "left" ? Arm::kLeft : Arm::kRight; };
  if (t.empty()) throw std::logic_error("empty ground action");
  if (t[0] == "grasp") return Primitive{PrimitiveKind::kGrasp, object(t.at(2)), arm(t.at(1))};
  if (t[0] == "push") return Primitive{PrimitiveKind::kPush, object(t.at(2)), arm(t.at(1))};
  if (t[0] == "hand-over") return Primitive{PrimitiveKind::kHandOver, object(t.at(1)), Arm::kLeft};
  if (t[0] == "store")
    return Primitive{PrimitiveKind::kPlaceInStorage, object(t.at(1)), Arm::kRight};
  if (t[0] == "release" || t[0] == "check") return std::nullopt;
  throw std::logic_error("clutter PDDL: unexpected ground action " + op_name);
}

}  // namespace

std::string PddlPlannerConfig::name() const {
  std::string n = search == "ucs" || search == "lama" ? search : search + "-" + heuristic;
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
  if (base == "ucs") {
    c.search = "ucs";
    c.heuristic = "blind";
    return c;
  }
  if (base == "lama") {  // pddl::PlannerConfiguration's lama (its own two heuristics)
    c.search = "lama";
    c.heuristic = "ff+lmcount";
    return c;
  }
  const auto dash = base.find('-');
  if (dash == std::string::npos) return std::nullopt;
  c.search = base.substr(0, dash);
  c.heuristic = base.substr(dash + 1);
  if (c.search != "astar" && c.search != "gbfs") return std::nullopt;
  const auto& known = pddl::heuristicNames();
  if (std::find(known.begin(), known.end(), c.heuristic) == known.end()) return std::nullopt;
  return c;
}

RunRecord runClutterPddl(const ClutterInstance& instance, const ClutterRunConfig& config,
                         const PddlPlannerConfig& planner, std::vector<Location>* final_locations) {
  const auto wall_start = Clock::now();
  const std::string domain_text = pddl::readTextFile(
      std::string(TAMP_DOMAINS_DIR) + "/" + pddl::writers::domainFile("clutter", planner.encoding));
  ClutterBackend backend = makeClutterBackend(instance, backendOptions(config));
  ClutterWorld& world = *backend.world;
  ClutterMotionPlanner& motion_planner = *backend.motion_planner;
  ClutterKnowledgeBase kb(instance);

  RunRecord r;
  r.domain = "clutter";
  r.planner = planner.name();
  r.planner_options = {{"search", planner.search},
                       {"heuristic", planner.heuristic},
                       {"encoding", planner.encoding},
                       {"objects_in_problem", planner.relevant_only ? "relevant" : "all"},
                       {"time_limit_s", std::to_string(planner.time_limit_s)},
                       {"candidates", std::to_string(config.candidates)}};
  r.world = config.world;
  r.objects = instance.objects.size();
  r.seed = instance.seed;
  r.failures = config.failures;

  auto targetHeld = [&] {
    const Location l = world.state().location(instance.target);
    return l == Location::kLeftHand || l == Location::kRightHand;
  };
  std::size_t plans = 0;
  bool stuck = false;
  while (!targetHeld()) {
    if (stuck) {
      r.status = "no_feasible_transition";
      break;
    }
    if (plans > planner.max_replans) {
      r.status = "depth_limit";
      break;
    }
    ++plans;
    // Task planning: write the problem from the KB, parse, ground, search.
    auto start = Clock::now();
    const SceneFromKb scene = sceneFromKb(kb, planner.relevant_only);
    const std::string problem_text =
        pddl::writers::writeClutterProblem(scene.scene, planner.encoding);
    const pddl::Domain domain = pddl::parseDomain(domain_text, "clutter-" + planner.encoding);
    const pddl::Problem problem = pddl::parseProblem(problem_text, domain, "kb-problem");
    const pddl::GroundTask task = pddl::ground(domain, problem);
    r.tp_grounding_s += since(start);

    pddl::SearchLimits limits;
    limits.time_seconds = planner.time_limit_s - r.tp_grounding_s - r.tp_search_s;
    if (limits.time_seconds <= 0) {
      r.status = "time_limit";
      break;
    }
    start = Clock::now();
    pddl::PlannerConfiguration search(task, {planner.search, planner.heuristic, 1, false});
    const pddl::SearchResult result = search.search(limits);
    r.tp_search_s += since(start);
    r.states_expanded += static_cast<std::size_t>(result.stats.expanded);
    r.states_generated += static_cast<std::size_t>(result.stats.generated);
    if (result.status != pddl::SearchStatus::kSolved) {
      r.status = result.status == pddl::SearchStatus::kUnsolvable ? "unsolvable"
                 : result.status == pddl::SearchStatus::kTimeout  ? "time_limit"
                                                                  : "memory_limit";
      break;
    }
    const pddl::PlanValidation validation = pddl::validatePlan(task, result.plan);
    if (!validation.valid)
      throw std::logic_error("clutter PDDL: the search returned an invalid plan: " +
                             validation.error);

    // Execution through the same motion planner and world as TMP-IDAN; any surprise replans.
    for (int op : result.plan) {
      start = Clock::now();
      const auto p = primitiveOf(task.op(op).name, scene);
      r.kb_time_s += since(start);
      if (!p) continue;
      const int candidates = motion_planner.simulate({*p}, kb.state());
      if (candidates == 0) {
        // The KB did not predict this: it learns what the motion level found in the way and the
        // problem is written again. With nothing learned the same plan would come back, so that
        // ends the run.
        const auto obstruction = motion_planner.lastObstruction();
        if (!obstruction || !kb.learn(*obstruction)) stuck = true;
        break;
      }
      int failures = 0;
      bool done = true;
      while (!world.execute(*p))
        if (++failures >= candidates || !world.state().possible(*p)) {
          done = false;
          break;
        }
      kb.perceive(world.state());
      if (!done) break;  // every candidate failed: replan from what perception sees
    }
  }
  if (r.status.empty()) r.status = "solved";
  r.depth = plans;
  r.replans = plans > 0 ? plans - 1 : 0;
  r.tp_time_s = r.tp_grounding_s + r.tp_search_s;
  r.mp_time_s = motion_planner.seconds();
  r.mp_attempts = motion_planner.attempts();
  r.mp_failures = motion_planner.failureCounts();
  r.executions = world.executions();
  r.execution_failures = world.failures();
  r.objects_rearranged = world.state().objectsRearranged();
  recordKnowledge(kb, r);
  r.peak_memory_mb = peakMemoryMb();
  r.wall_time_s = since(wall_start);
  if (final_locations) *final_locations = world.state().locations();
  return r;
}

}  // namespace tamp::domains::clutter
