#pragma once
// The push-by-sweep skill (paper 6.1.1: a blocking object too large to grasp is pushed out of
// the way), planned kinematically and carried out by contact in the simulator.
//
// The object is pushed sideways: perpendicular to the line arm -> object, to either side, so
// that it leaves the approach corridor of what lies behind it; when no sideways push clears the
// corridor, directions turned away from the arm (up to 1 rad) are tried: an object pushed past
// the ones it blocked stands no longer between them and the arm. Only when none of those gives
// a push at any distance, the fallback directions: 1.4 rad away (nearly straight away), then
// 0.5 rad towards the arm, into the free strip nearer the robot. A push is a sweep of the closed
// fingertips at a few centimetres above the table (low, so a tall slender object slides instead
// of tipping), the gripper tilted back from the vertical so that the hand stays clear of the
// object's top. A candidate is kept when
// - the object's path and end footprint stay on the table, off the storage area and the
//   hand-over spot, and clear of every other object's footprint ahead of it (a neighbour close
//   behind is only left further behind; whether the hand fits beside it is the arm's check);
// - the caller's blocking test (a callback: what "in the way" means is the domain's) says the
//   object no longer blocks at its end pose;
// - IK reaches a hover pose above the sweep start and then every Cartesian step down, through
//   the sweep and back up, without jumps, and the arm touches nothing on the way but the
//   object, and that with its fingers only.
// pushBySweep carries a candidate out: OMPL to the hover configuration, then `contact` as it is;
// executePush carries out one whose free motion an in-the-loop simulation already planned.

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct PushOptions {
  std::vector<double> distances{0.10, 0.14, 0.18,
                                0.22, 0.30, 0.38};  ///< m the object moves, tried in order
  /// rad the direction is turned from sideways away from the arm, tried in order
  std::vector<double> turns{0.0, 0.5, 1.0};
  /// tried, in order, only when `turns` give no push at any distance
  std::vector<double> fallback_turns{1.4, -0.5};
  std::vector<double> tilts{0.7, 0.5};  ///< rad of the approach axis from the downward vertical
  double tip_height = 0.012;            ///< tool frame (between the fingertips) above the table
  double hover = 0.08;                  ///< hover pose above the sweep start
  double contact_gap = 0.015;           ///< between the fingers and the object before the sweep
  double step = 0.01;                   ///< m per Cartesian step
  double clearance = 0.015;             ///< of the object's path from other footprints
  double table_margin = 0.03;           ///< of the end footprint from the table's edge
  double speed_scale = 0.1;  ///< of the simulator's joint speed during the contact motion
  /// The run's overall deadline: past it no further candidate is tried (each costs IK along
  /// its whole sweep), and the pushes found so far are returned.
  Deadline deadline{};
};

struct PushMotion {
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  ///< unit, world xy
  double distance = 0.0;
  double tilt = 0.0;
  Eigen::VectorXd hover;                 ///< all robot variables: the OMPL goal
  std::vector<Eigen::VectorXd> contact;  ///< descent, sweep, back-off and lift, in order
  double speed_scale = 1.0;              ///< to execute `contact` at (Simulator::executePath)
};

/// A push with its free motion planned (an in-the-loop simulation's solution): the path from the
/// robot's state, fingers closed, to motion.hover (all robot variables per state), and its cost
/// (the joint-space length FBT orders the candidates by).
struct PlannedPush {
  PushMotion motion;
  std::vector<Eigen::VectorXd> path;
  double cost = 0.0;
};

/// Blocking test of the caller on a hypothetical scene: does the pushed object still block?
using StillBlocks = std::function<bool(const Scene&)>;

/// Candidate pushes of `object` by `agent` in the context's scene and state (whose region
/// "table_top" is the table; `keep_free` regions are not pushed into), best first: the smallest
/// distance that clears the blocking test, the side with more room first. Empty: no push.
std::vector<PushMotion> planPushes(const PlanningContext& context, const Agent& agent,
                                   const std::string& object, const std::vector<Region>& keep_free,
                                   const StillBlocks& still_blocks, std::mt19937_64& rng,
                                   const PushOptions& options = {});

/// What stands in the way when planPushes finds no push, for up to `ways` candidate pushes that
/// pass the other planar checks (end on the table and off `keep_free`, no longer blocking there),
/// each set once (scene order): first the other objects on the paths that meet some, fewest
/// first; then, for paths clear of them, the other objects the arm touches on its way along
/// the path (hover, descent, sweep, lift, with IK that ignores them: in dense clutter the hand
/// behind the object meets its neighbours). Empty when no candidate gets that far. Clearing one
/// set gives the push room (the knowledge base learns it as blockers of the pushed object).
std::vector<std::vector<std::string>> pushPathObstructions(
    const PlanningContext& context, const Agent& agent, const std::string& object,
    const std::vector<Region>& keep_free, const StillBlocks& still_blocks, std::size_t ways = 6,
    const PushOptions& options = {});

struct SweepOutcome {
  ActionResult result;  ///< Done when a sweep was carried out (whatever it did to the object)
  std::vector<ObjectState> before;  ///< the objects as they stood when the sweep began
};

/// Carries out the first of `motions` (best first) the arm can reach: fingers closed where the
/// arm is, OMPL to its hover configuration (options.attempts per motion, seeded by
/// `next_seed`), the contact motion at its speed, settle. `fail`: the fingertips slip past the
/// object, which stays put. The caller judges the outcome and retreats (retreat.h).
SweepOutcome pushBySweep(Simulator& sim, const std::string& agent,
                         const std::vector<PushMotion>& motions, const MotionOptions& options,
                         const std::function<std::uint64_t()>& next_seed, bool fail = false);

/// Carries out a planned push: fingers closed where the arm is, push.path, the contact motion at
/// its speed, settle; no OMPL query. The robot must be at push.path.front() once its fingers are
/// closed (startsAt). `fail` as pushBySweep's.
SweepOutcome executePush(Simulator& sim, const std::string& agent, const PlannedPush& push,
                         bool fail = false);

/// Whether `push` starts where `agent` of `sim` is now, fingers closed (every robot variable
/// within `tolerance` rad or m): the plan can be executed as it is.
bool startsAt(const Simulator& sim, const std::string& agent, const PlannedPush& push,
              double tolerance = 1e-6);

}  // namespace tamp::geometry
