#pragma once
// Costs of paths and heuristic estimates. Operator costs are non-negative 32-bit integers (the
// parser rejects larger ones with a located error); every sum of them (g, h, f, the atom costs of
// the relaxations, LM-cut's cuts) is a 64-bit Cost, so a plan of up to 2^31 steps at the largest
// operator cost still fits. The dead-end value lies above every finite estimate.
//
// Cost types (Fast Downward's `cost_type` / `adapt_costs`): satisficing configurations such as
// LAMA let heuristics and search see every operator at cost 1 (`one`) or cost + 1 (`plusone`), so
// that zero-cost bookkeeping actions are not free for the guidance; plans are still reported and
// validated at their real cost.
#include <cstdint>
#include <limits>
#include <string>

namespace tamp::pddl {

using Cost = std::int64_t;

/// Above every finite cost: the estimate of a provable dead end, or "not reached".
constexpr Cost kInfiniteCost = std::numeric_limits<Cost>::max();
/// Saturation bound of sums that can grow exponentially (h_add along AND chains); far below
/// kInfiniteCost so that adding one more operator cost can never overflow.
constexpr Cost kCostCap = Cost{1} << 62;

/// a + b for non-negative a, b, saturating at kCostCap.
constexpr Cost saturatingAdd(Cost a, Cost b) {
  return a >= kCostCap - b ? kCostCap : a + b;
}

enum class CostType { kNormal, kOne, kPlusOne };

/// "normal", "one", "plusone"; throws PddlError otherwise.
CostType parseCostType(const std::string& name);
std::string toString(CostType type);

/// An operator's cost as seen under `type`.
constexpr Cost adjustedCost(int cost, CostType type) {
  switch (type) {
    case CostType::kOne:
      return 1;
    case CostType::kPlusOne:
      return Cost{cost} + 1;
    case CostType::kNormal:
      break;
  }
  return cost;
}

}  // namespace tamp::pddl
