#include "tamp/domains/kitchen/symbolic_kitchen_world.h"

#include <stdexcept>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::kitchen {

const char* toString(Agent agent) {
  static const char* const kNames[] = {"right_arm", "left_arm", "base"};
  return kNames[static_cast<int>(agent)];
}

std::optional<Agent> agentOf(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::kNavigate:
      return Agent::kBase;
    case PrimitiveKind::kPick:
    case PrimitiveKind::kPlace:
      return p.arm == Arm::kLeft ? Agent::kLeftArm : Agent::kRightArm;
    default:
      return std::nullopt;
  }
}

void KitchenExecutionCounts::count(const KitchenState& before, const Primitive& p) {
  if (p.kind == PrimitiveKind::kPick && p.item.kind == ItemKind::kRadish &&
      before.placeOf(p.item) == Place{PlaceKind::kRadishHome, p.item.index})
    ++radish_moves;
  if (const auto agent = agentOf(p))
    ++by_agent[static_cast<std::size_t>(*agent)];
  else
    ++non_geometric;
}

SymbolicKitchenWorld::SymbolicKitchenWorld(const KitchenLayout& layout, KitchenState start)
    : layout_(layout), state_(std::move(start)) {}

bool SymbolicKitchenWorld::execute(const Primitive& p) {
  if (!state_.possible(p) || !geometricallyFeasible(layout_, state_, p))
    throw std::logic_error("symbolic kitchen world: " + toString(p) +
                           " executed without a motion (not possible or infeasible)");
  counts_.count(state_, p);
  state_.apply(p);
  ++executions_;
  return true;
}

int SymbolicKitchenMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                           const KitchenState& state) {
  obstruction_.reset();
  KitchenState s = state;
  for (const Primitive& p : plan) {
    if (!s.possible(p)) return 0;
    if (const auto agent = agentOf(p)) {
      AgentFigures& f = agents_[static_cast<std::size_t>(*agent)];
      const ScopedTimer timer(f.seconds);
      ++f.attempts;
      if (!geometricallyFeasible(layout_, s, p)) {
        obstruction_ = KitchenObstruction{p, std::nullopt};
        return 0;
      }
    }
    s.apply(p);
  }
  return 1;
}

std::size_t totalAttempts(const std::array<AgentFigures, kAgents>& agents) {
  std::size_t n = 0;
  for (const AgentFigures& f : agents) n += f.attempts;
  return n;
}

double totalSeconds(const std::array<AgentFigures, kAgents>& agents) {
  double s = 0.0;
  for (const AgentFigures& f : agents) s += f.seconds;
  return s;
}

}  // namespace tamp::domains::kitchen
