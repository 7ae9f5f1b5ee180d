#include "tamp/domains/hanoi/hanoi_idan_interface.h"

#include <stdexcept>
#include <string>
#include <string_view>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::hanoi {
namespace {

// The rod numbers (1-3) at the end of `name` after `prefix` ("select_move_12" -> {1, 2}),
// 0-based; nothing when `name` does not start with `prefix`.
std::optional<std::vector<int>> rodsAfter(std::string_view name, std::string_view prefix,
                                          std::size_t count) {
  if (name.substr(0, prefix.size()) != prefix) return std::nullopt;
  std::vector<int> rods;
  for (char c : name.substr(prefix.size()))
    if (c >= '1' && c <= '3') rods.push_back(c - '1');
  if (rods.size() != count) return std::nullopt;
  return rods;
}

std::string selectArcName(Move m) {
  return "select_move_" + std::to_string(m.from + 1) + std::to_string(m.to + 1);
}

std::string putBackArcName(int rod) {
  return "put_back_on_" + std::to_string(rod + 1);
}

}  // namespace

HanoiIdanInterface::HanoiIdanInterface(HanoiWorld& world, HanoiKnowledgeBase& kb,
                                       HanoiMotionPlanner& planner)
    : world_(world), kb_(kb), planner_(planner) {}

std::vector<std::pair<idan::ArcId, double>> HanoiIdanInterface::groundCosts(
    const idan::AugmentedGraph& graph) {
  const ScopedTimer timer(kb_seconds_);
  kb_.forgetWhenCutOff();  // what was learned may have closed every way to the goal
  std::vector<std::pair<idan::ArcId, double>> costs;
  const auto move_costs = kb_.moveCosts();
  for (std::size_t i = 0; i < kMoves.size(); ++i)
    if (const auto arc = graph.graph().findArc(selectArcName(kMoves[i])))
      costs.emplace_back(*arc, move_costs[i]);
  // A put-back: the policy's cost of where it leads, plus its arc's (dearer than a move on,
  // which comes first while one has a motion).
  for (int rod = 0; rod < kRods; ++rod)
    if (const auto arc = graph.graph().findArc(putBackArcName(rod)))
      costs.emplace_back(*arc, kb_.putBackCost(rod) + graph.graph().arc(*arc).cost);
  return costs;
}

std::optional<std::vector<Primitive>> HanoiIdanInterface::ground(const idan::HyperArc& arc) {
  const std::string_view name = arc.name;
  const HanoiState& state = kb_.state();
  const auto& selected = kb_.selected();
  using Prims = std::vector<Primitive>;
  if (name == "update_scene") return Prims{};
  if (const auto r = rodsAfter(name, "pick_from_", 2)) {
    if (!selected || selected->move != Move{(*r)[0], (*r)[1]}) return std::nullopt;
    // A move that goes on after a failed place or hand-over: the disk is picked already.
    if (selected->picked) {
      if (!state.held(selected->arm)) return std::nullopt;
      return Prims{};
    }
    if (!state.handsFree()) return std::nullopt;
    return Prims{{PrimitiveKind::kPick, selected->arm, (*r)[0]}};
  }
  if (const auto r = rodsAfter(name, "place_after_handover_on_", 1)) {
    if (!selected || !selected->hand_over || selected->move.to != (*r)[0]) return std::nullopt;
    const Arm taker = otherArm(selected->arm);
    if (!state.held(taker)) return std::nullopt;
    return Prims{{PrimitiveKind::kPlace, taker, (*r)[0]}};
  }
  if (const auto r = rodsAfter(name, "place_", 2)) {
    if (!selected || selected->hand_over || selected->move != Move{(*r)[0], (*r)[1]} ||
        !state.held(selected->arm))
      return std::nullopt;
    return Prims{{PrimitiveKind::kPlace, selected->arm, (*r)[1]}};
  }
  for (const Arm taker : {Arm::kLeft, Arm::kRight}) {
    const std::string side = toString(taker);
    const Arm giver = otherArm(taker);
    if (const auto r = rodsAfter(name, "hand_to_" + side + "_from_", 1)) {
      if (!selected || !selected->hand_over || selected->arm != giver ||
          selected->move.from != (*r)[0] || !state.held(giver))
        return std::nullopt;
      return Prims{{PrimitiveKind::kHandOver, giver, (*r)[0]}};
    }
    if (name == "release_to_" + side) {
      // The giver lets go and backs off: no change of configuration.
      if (!selected || !selected->hand_over || !state.held(taker)) return std::nullopt;
      return Prims{};
    }
  }
  if (rodsAfter(name, "check_after_", 1)) {
    if (!state.handsFree()) return std::nullopt;
    return Prims{};
  }
  if (name == "all_disks_on_goal_rod") {
    if (!kb_.goalReached()) return std::nullopt;
    return Prims{};
  }
  if (name == "disks_left_to_move") {
    if (kb_.goalReached() || !state.handsFree()) return std::nullopt;
    return Prims{};
  }
  throw std::invalid_argument("hanoi domain: hyper-arc '" + arc.name +
                              "' is not one the Hanoi TMP interface knows (select_move_ij, "
                              "put_back_on_i, pick_from_i_for_j, place_i_on_j, "
                              "hand_to_left_from_i, "
                              "hand_to_right_from_i, release_to_left, release_to_right, "
                              "place_after_handover_on_j, check_after_j, all_disks_on_goal_rod, "
                              "disks_left_to_move, update_scene)");
}

std::optional<MovePlan> HanoiIdanInterface::simulatedPlan(Move move) {
  std::optional<MovePlan> plan;
  {
    const ScopedTimer timer(kb_seconds_);
    plan = kb_.planFor(move);
  }
  // The whole move is simulated before its first primitive: a place or hand-over without motion
  // found only after the pick would leave the disk in a hand. What the simulation finds in the
  // way is learned, and the KB's next best plan of the move (the other arm, a hand-over) is
  // tried.
  while (plan) {
    if (planner_.simulate(plan->primitives(), kb_.state()) > 0) return plan;
    const ScopedTimer timer(kb_seconds_);
    const auto obstruction = planner_.lastObstruction();
    if (!obstruction || !kb_.learn(*obstruction)) break;
    plan = kb_.planFor(move);
  }
  return std::nullopt;
}

idan::TransitionResult HanoiIdanInterface::selectMove(Move move) {
  if (kb_.selected()) return idan::TransitionResult::noMotion();  // one move per graph
  const std::optional<MovePlan> plan = simulatedPlan(move);
  if (!plan) return idan::TransitionResult::noMotion();
  kb_.select(*plan);
  return idan::TransitionResult::executed(kb_.perceive(world_.state()));
}

idan::TransitionResult HanoiIdanInterface::putBack(int rod) {
  if (kb_.selected() || kb_.state().handsFree()) return idan::TransitionResult::noMotion();
  const std::optional<MovePlan> plan = simulatedPlan(Move{rod, rod});
  if (!plan) return idan::TransitionResult::noMotion();
  return executeAll(plan->primitives());
}

idan::TransitionResult HanoiIdanInterface::executeAll(const std::vector<Primitive>& plan) {
  for (const Primitive& p : plan)
    if (!world_.execute(p)) {
      kb_.perceive(world_.state());
      return idan::TransitionResult::allFailed();
    }
  return idan::TransitionResult::executed(kb_.perceive(world_.state()));
}

idan::TransitionResult HanoiIdanInterface::execute(const idan::AugmentedGraph& graph,
                                                   idan::ArcId arc) {
  const std::string_view name = graph.graph().arc(arc).name;
  if (const auto r = rodsAfter(name, "select_move_", 2)) return selectMove(Move{(*r)[0], (*r)[1]});
  if (const auto r = rodsAfter(name, "put_back_on_", 1)) return putBack((*r)[0]);
  std::optional<std::vector<Primitive>> plan;
  {
    const ScopedTimer timer(kb_seconds_);
    plan = ground(graph.graph().arc(arc));
  }
  if (!plan) return idan::TransitionResult::noMotion();
  if (plan->empty()) return idan::TransitionResult::executed(kb_.perceive(world_.state()));
  const int candidates = planner_.simulate(*plan, kb_.state());
  if (candidates == 0) {
    // The selected move was simulated with a motion, so this is a place asked again with the
    // disk as the simulator holds it: learned, and the next graph selects again (NULL: a
    // retry graph) from the hand.
    const ScopedTimer timer(kb_seconds_);
    if (const auto obstruction = planner_.lastObstruction()) kb_.learn(*obstruction);
    kb_.deselect();
    return idan::TransitionResult::allFailed();
  }
  return executeAll(*plan);
}

}  // namespace tamp::domains::hanoi
