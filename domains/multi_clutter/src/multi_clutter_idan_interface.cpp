#include "tamp/domains/multi_clutter/multi_clutter_idan_interface.h"

#include <stdexcept>
#include <string>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/trace_names.h"

namespace tamp::domains::multi_clutter {
namespace {

// "grasp robot2 o14", one per primitive: what a trace says the transition was grounded to.
std::vector<std::string> describe(const MultiClutterScene& scene,
                                  const std::vector<Primitive>& plan) {
  std::vector<std::string> out;
  for (const Primitive& p : plan)
    out.push_back(std::string(toString(p.kind)) + " " + scene.robots[p.robot].name + " " +
                  scene.objects[p.object].name);
  return out;
}

// What the motion level found when P was empty, as the knowledge base was told it.
std::string describe(const MultiClutterScene& scene, const GraspObstruction& obstruction,
                     bool learnt) {
  std::string text = "in the way: " + traceNames(scene.objects, obstruction.in_the_way) +
                     "; with a way in: " + traceNames(scene.objects, obstruction.graspable);
  for (const auto& [b, way] : obstruction.their_way)
    text += "; in " + scene.objects[b].name + "'s way: " + traceNames(scene.objects, way);
  if (!obstruction.graspable_now.empty())
    text += "; a way in now: " + traceNames(scene.objects, obstruction.graspable_now);
  return text + (learnt ? "" : "; nothing learnt");
}

}  // namespace

MultiClutterIdanInterface::MultiClutterIdanInterface(MultiClutterWorld& world,
                                                     MultiClutterKnowledgeBase& kb,
                                                     MultiClutterMotionPlanner& planner,
                                                     RobotId robot)
    : world_(world), kb_(kb), planner_(planner), robot_(robot) {}

std::optional<std::vector<Primitive>> MultiClutterIdanInterface::ground(
    const idan::HyperArc& arc) const {
  std::vector<Primitive> plan;
  MultiClutterState scratch = kb_.state();  // later actions see the effects of earlier ones
  for (const idan::Action& action : arc.actions) {
    if (action.role != "robot")
      throw std::invalid_argument("multi_clutter domain: hyper-arc '" + arc.name + "' has role '" +
                                  action.role + "', expected robot");
    Primitive p{Primitive::Kind::kGrasp, 0, robot_};
    if (action.name == "grasp") {
      if (action.arguments.empty()) return std::nullopt;
      const auto held = scratch.held(robot_);
      // Already in hand from an interrupted transition (a store or retrieval that failed): the
      // grasp is done; a different object in hand must go first.
      if (held && (action.arguments[0] == "target" ? *held == target_ : *held != target_)) continue;
      const auto object = kb_.ground(action.arguments[0], robot_, target_);
      if (!object || kb_.noWayIn(robot_, *object)) return std::nullopt;
      p.object = *object;
    } else if (action.name == "lift" || action.name == "place") {
      const auto held = scratch.held(robot_);
      // Putting down what it holds found no motion here, again and again: not this way.
      if (!held || kb_.placeBlocked(robot_)) return std::nullopt;
      p.kind = action.name == "lift" && !store_target_ ? Primitive::Kind::kRetrieve
                                                       : Primitive::Kind::kStore;
      p.object = *held;
    } else {
      throw std::invalid_argument("multi_clutter domain: hyper-arc '" + arc.name +
                                  "' has action '" + action.name +
                                  "', expected grasp, lift or place");
    }
    if (!scratch.applicable(p)) return std::nullopt;
    scratch.apply(p);
    plan.push_back(p);
  }
  return plan;
}

idan::TransitionResult MultiClutterIdanInterface::execute(const idan::AugmentedGraph& graph,
                                                          idan::ArcId arc) {
  const Stopwatch grounding;
  const auto plan = ground(graph.graph().arc(arc));
  grounding_seconds_ += grounding.seconds();
  if (!plan) return idan::TransitionResult::noMotion();
  const MultiClutterScene& scene = kb_.instance().scene();
  const int candidates = planner_.simulate(*plan, kb_.state());
  if (candidates == 0) {
    // P is empty. When the KB learns from what the motion level found (new obstacles, or that
    // this grasp has no way in here) the answer is NULL: the loop grows a new graph from this
    // configuration, whose arcs are grounded with that knowledge (re-arrange the new obstacles
    // first, or another object). Nothing new: the arc is infeasible in this graph.
    const auto obstruction = planner_.lastObstruction();
    const bool learnt =
        obstruction && timed(grounding_seconds_, [&] { return kb_.learn(*obstruction); });
    auto result = learnt ? idan::TransitionResult::allFailed() : idan::TransitionResult::noMotion();
    return std::move(result).with(
        describe(scene, *plan),
        obstruction ? describe(scene, *obstruction, learnt) : std::string("no candidate motion"));
  }
  // FBT then Execute: every candidate is equally good here; a failure moves to the next one.
  int failures = 0;
  for (const Primitive& p : *plan)
    while (!world_.execute(p))
      if (++failures >= candidates || !world_.state().possible(p)) {
        kb_.perceive(world_.state());
        return idan::TransitionResult::allFailed().with(
            describe(scene, *plan), std::to_string(failures) + " executions failed");
      }
  return idan::TransitionResult::executed(kb_.perceive(world_.state()))
      .with(describe(scene, *plan));
}

}  // namespace tamp::domains::multi_clutter
