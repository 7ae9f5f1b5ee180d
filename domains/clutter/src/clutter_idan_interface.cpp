#include "tamp/domains/clutter/clutter_idan_interface.h"

#include <stdexcept>
#include <string>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/trace_names.h"

namespace tamp::domains::clutter {
namespace {

std::optional<Arm> armOfRole(const std::string& role) {
  if (role == "left_arm") return Arm::kLeft;
  if (role == "right_arm") return Arm::kRight;
  return std::nullopt;
}

// "grasp left o3", one per primitive: what a trace says the transition was grounded to.
std::vector<std::string> describe(const ClutterInstance& instance,
                                  const std::vector<Primitive>& plan) {
  std::vector<std::string> out;
  for (const Primitive& p : plan)
    out.push_back(std::string(toString(p.kind)) + " " + toString(p.arm) + " " +
                  instance.objects[p.object].name);
  return out;
}

// What the motion level found when P was empty: each way's objects in the way.
std::string describe(const ClutterInstance& instance,
                     const std::optional<MotionObstruction>& obstruction) {
  if (!obstruction) return "no candidate motion";
  std::string text;
  for (const auto& way : obstruction->ways)
    text += (text.empty() ? "in the way: " : "; or: ") + traceNames(instance.objects, way);
  return (text.empty() ? "nothing movable in the way" : text) +
         "; with a way in: " + traceNames(instance.objects, obstruction->graspable);
}

}  // namespace

ClutterIdanInterface::ClutterIdanInterface(ClutterWorld& world, ClutterKnowledgeBase& kb,
                                           ClutterMotionPlanner& planner,
                                           TargetGraspQuery* target_query)
    : world_(world), kb_(kb), planner_(planner), target_query_(target_query) {}

std::optional<std::vector<Primitive>> ClutterIdanInterface::ground(
    const idan::HyperArc& arc) const {
  std::vector<Primitive> plan;
  ClutterState scratch = kb_.state();  // later actions see the effects of earlier ones
  for (const idan::Action& action : arc.actions) {
    const auto fixed_arm = armOfRole(action.role);
    auto heldBy = [&](Arm arm) { return scratch.held(arm); };
    std::optional<Primitive> p;
    if (action.name == "grasp" || action.name == "push") {
      if (action.arguments.empty()) return std::nullopt;
      const auto object = kb_.ground(action.arguments[0]);
      if (!object) return std::nullopt;
      if (scratch.location(*object) == Location::kLeftHand ||
          scratch.location(*object) == Location::kRightHand)
        continue;  // already in hand from an interrupted re-arrangement
      // The paper grounds `arm` by geometry: the closest arm, else the other
      // (ClutterKnowledgeBase).
      const auto arm = fixed_arm ? fixed_arm : kb_.armFor(scratch, *object);
      if (!arm) return std::nullopt;
      p = Primitive{action.name == "grasp" ? PrimitiveKind::kGrasp : PrimitiveKind::kPush, *object,
                    *arm};
    } else if (action.name == "lift") {
      const ObjectId target = kb_.instance().target;
      for (Arm arm : {Arm::kLeft, Arm::kRight})
        if (heldBy(arm) == target) p = Primitive{PrimitiveKind::kLift, target, arm};
      if (!p) return std::nullopt;
    } else if (action.name == "place" || action.name == "hand_over") {
      const Arm arm = fixed_arm.value_or(Arm::kRight);
      const auto object = heldBy(arm);
      // Not when the knowledge base believes this arm cannot move the object from here (its
      // place had no motion kNoMotionTries times in this configuration).
      if (!object || !kb_.reachable(*object, arm)) return std::nullopt;
      p = Primitive{
          action.name == "place" ? PrimitiveKind::kPlaceInStorage : PrimitiveKind::kHandOver,
          *object, arm};
    } else if (action.name == "take_over") {
      continue;  // the receiving half of hand_over
    } else {
      throw std::invalid_argument("clutter domain: hyper-arc '" + arc.name + "' has action '" +
                                  action.name +
                                  "', expected grasp, push, lift, place, hand_over or take_over");
    }
    if (!scratch.applicable(*p)) return std::nullopt;
    scratch.apply(*p);
    plan.push_back(*p);
  }
  return plan;
}

idan::TransitionResult ClutterIdanInterface::execute(const idan::AugmentedGraph& graph,
                                                     idan::ArcId arc) {
  if (target_query_) target_query_->ask();  // motion planning, not grounding
  const Stopwatch grounding;
  const auto plan = ground(graph.graph().arc(arc));
  grounding_seconds_ += grounding.seconds();
  if (!plan) return idan::TransitionResult::noMotion();

  int candidates = planner_.simulate(*plan, kb_.state());
  if (candidates == 0) {
    // P is empty: the answer is NULL, and the loop grows a new graph from this configuration
    // (paper 6.1.1/6.2: "due to motion planning failure, a new graph is expanded"), whatever the
    // KB learns. The new graph's arcs are grounded with what the motion level found in the way (a
    // blocker, or one more failure of this arm on this object, after kNoMotionTries of which the
    // KB grounds another arm or none); the next query on the same motion draws new seeds
    // (geometric_clutter_motion_planner.h). The depth limit ends a run that never finds one.
    const auto obstruction = planner_.lastObstruction();
    if (obstruction) kb_.learn(*obstruction);
    return idan::TransitionResult::allFailed().with(describe(kb_.instance(), *plan),
                                                    describe(kb_.instance(), obstruction));
  }

  // FBT then Execute: the motion planner offered its plans cheapest first (the world executes
  // them in that order); a failed execution moves to the next one.
  int failures = 0;
  for (std::size_t i = 0; i < plan->size(); ++i) {
    const Primitive& p = (*plan)[i];
    if (i > 0 && p.kind != PrimitiveKind::kLift && planner_.simulatesFirstMotionOnly()) {
      // A later motion (a store after a hand-over) starts where the earlier ones left the world,
      // which only executing them reaches: it is simulated there, before it executes, and no
      // motion for it is the same NULL answer as for the first.
      const std::vector<Primitive> rest(plan->begin() + static_cast<std::ptrdiff_t>(i),
                                        plan->end());
      candidates = planner_.simulate(rest, world_.state());
      failures = 0;
      if (candidates == 0) {
        const auto obstruction = planner_.lastObstruction();
        if (obstruction) kb_.learn(*obstruction);
        kb_.perceive(world_.state());
        return idan::TransitionResult::allFailed().with(describe(kb_.instance(), *plan),
                                                        describe(kb_.instance(), obstruction));
      }
    }
    while (!world_.execute(p)) {
      // A failure may change the state (clutter_world.h): retry only what still applies.
      if (++failures >= candidates || !world_.state().possible(p)) {
        kb_.perceive(world_.state());
        return idan::TransitionResult::allFailed().with(
            describe(kb_.instance(), *plan), std::to_string(failures) + " executions failed");
      }
    }
  }
  return idan::TransitionResult::executed(kb_.perceive(world_.state()))
      .with(describe(kb_.instance(), *plan));
}

}  // namespace tamp::domains::clutter
