#pragma once
// The lift-clear skill: a held object that touches a movable body (a pick's lift, which has no
// collision check, left it among its neighbours, or found no straight way up and left it where it
// stood) rises until its bottom is above every other movable body, its orientation kept, in
// Cartesian steps. Straight up first; where IK cannot follow the vertical (the arm folded close
// to its base, a joint at its limit), the rise also backs the object out along the way the hand
// came in to grasp it (the corridor the pre-grasp kept clear), by a share of the height.

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct LiftClearOptions {
  double clearance = 0.02;  ///< m between the object's bottom and the highest other top
  double step = 0.01;       ///< m per Cartesian step (straightToolPath)
  /// Each rise tried, in order: the horizontal back-off along the approach axis as a share of
  /// the height (0: straight up).
  std::vector<double> back_off = {0.0, 0.5, 1.0};
  /// Shares of the height tried after the whole rise by every back-off: the most of it IK
  /// follows that ends clear.
  std::vector<double> partial = {0.75, 0.5, 0.25};
};

enum class LiftClearOutcome {
  NotNeeded,  ///< nothing held, or what is held touches nothing movable
  Lifted,     ///< a rise that ends clear was executed
  NoRise,     ///< no rise IK follows ends clear; the arm has not moved
};

/// The states (all variables, the start left out) of the first rise of `options` from
/// `context.state` that IK follows and that ends valid in `checker`; nothing when what `agent`
/// holds is already clear (valid), or no rise is found.
std::optional<std::vector<Eigen::VectorXd>> liftClearPath(const PlanningContext& context,
                                                          const Agent& agent,
                                                          CollisionChecker& checker,
                                                          const LiftClearOptions& options,
                                                          std::mt19937_64& rng);

/// Lifts what `agent` holds in `sim` clear of the movable bodies (liftClearPath, checked in the
/// collision world of `motion`); `ik_seed` seeds the rise's IK, asked only when a rise is
/// needed (a caller's seed stream draws nothing when the object is clear).
LiftClearOutcome liftClear(Simulator& sim, const std::string& agent, const MotionOptions& motion,
                           const LiftClearOptions& options,
                           const std::function<std::uint64_t()>& ik_seed);

}  // namespace tamp::geometry
