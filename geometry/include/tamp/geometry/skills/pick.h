#pragma once
// The pick skill: side grasps of the object (grasp_generator.h) whose IK solution is collision
// free with the object left out, straight-on grasps first; for each, a pre-grasp configuration in
// the grasp's IK branch (so the unchecked approach moves the tool straight in), OMPL to it, the
// approach, the grasp, and a lift straight up (in the grasp's IK branch too; none without one). A
// pick that fails (the caller's failure draw) closes on nothing and backs off to the pre-grasp.
// A caller may give its own grasps (a rim grasp of a disk) and a long lift in Cartesian steps (a
// disk off its rod): then a grasp whose branch cannot lift straight is not tried.

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct PickOptions {
  MotionOptions motion;
  GraspOptions grasp;
  double lift = 0.10;  ///< m, straight up after the grasp
  /// m per Cartesian step of the lift (straightToolPath); 0: one joint-space segment. A long
  /// lift (a disk off its rod) needs steps: one segment drifts off the vertical. With steps, the
  /// lift is planned with the grasp: a grasp whose IK branch cannot lift straight is skipped.
  double lift_step = 0.0;
  /// m per Cartesian step of the approach from the pre-grasp to the grasp (straightToolPath,
  /// planned from the grasp outwards as a place's descent is, each step within a quarter of its
  /// length of the line, every state collision checked); 0: one joint-space segment, not
  /// checked, which movesToolStraight lets stray up to 2 cm from the line, more than fingers
  /// opened a little wider than the object leave beside it (a finger knocked over a block it
  /// came in to).
  double approach_step = 0.0;
  /// With lift_step: every state of the lift clear of everything but the object (pick's checker
  /// without it): the forearm may sweep down through a neighbour while the tool rises straight.
  /// Off: the lift is not checked (a disk's rim grasp lifts it along its rod).
  bool lift_clear = false;
  /// Given: the grasps to try, in order, each with its IK joints, instead of the object's side
  /// grasps (e.g. rim grasps of a disk too wide for the gripper: Grasp::axis_distance); empty:
  /// no grasp.
  std::optional<std::vector<Grasp>> grasps;
};

/// A planned pick: the free motion from the robot's state to the pre-grasp configuration of
/// `grasp` (all variables, start first), the grasp configuration it approaches straight, and its
/// cost (the path's joint-space length), as an in-the-loop simulation plans it before execution.
struct PickMotion {
  Grasp grasp;
  std::vector<Eigen::VectorXd> path;
  Eigen::VectorXd at;
  double cost = 0.0;
  /// The lift's states after the grasp when planned with it (PickOptions::lift_step > 0);
  /// empty: executePick solves the lift itself.
  std::vector<Eigen::VectorXd> lift = {};
  /// The approach's states after the pre-grasp, `at` last, when planned in steps
  /// (PickOptions::approach_step > 0); empty: one joint-space segment to `at`.
  std::vector<Eigen::VectorXd> approach = {};
};

/// What the pick needs of `grasp` before its free motion, checked as pick() checks it: the grasp
/// configuration (the gripper opened around the object), a pre-grasp configuration in the
/// grasp's IK branch valid in `checker` (straightPreGrasp; with options.approach_step, the end of
/// the stepped approach planned back out from the grasp) and, with options.lift_step, the
/// straight lift (every state of it valid in `lift_checker` when one is given: the robot clear of
/// everything but the object it lifts, e.g. its forearm of a neighbour the tool passes above);
/// nothing when one is missing. The result's path is the free motion's goal alone (the pre-grasp
/// configuration) and its cost 0. `context.state`: the robot as the pick starts, its gripper
/// open. An in-the-loop simulation asks it to know whether a pick can be carried out.
std::optional<PickMotion> pickGoal(const PlanningContext& context, const Agent& agent,
                                   const Grasp& grasp, const PickOptions& options,
                                   CollisionChecker& checker, std::mt19937_64& rng,
                                   CollisionChecker* lift_checker = nullptr);

/// Carries out a planned pick in `sim`: the path, the straight approach, the grasp (`fails` asked
/// once) and the lift; no OMPL query. The robot must be at motion.path.front() (arm joints).
ActionResult executePick(Simulator& sim, const std::string& agent, const std::string& object,
                         const PickMotion& motion, const PickOptions& options, std::mt19937_64& rng,
                         const std::function<bool()>& fails = {});

/// Picks `object` with `agent`. `rng` samples grasps and IK, `next_seed` seeds each OMPL attempt,
/// `fails` is asked once, when the gripper closes, whether this execution fails.
ActionResult pick(Simulator& sim, const std::string& agent, const std::string& object,
                  const PickOptions& options, std::mt19937_64& rng,
                  const std::function<std::uint64_t()>& next_seed,
                  const std::function<bool()>& fails = {});

/// Picks `object` with `agent` through the first of `goals` (pickGoal's, found before, best
/// first) whose pre-grasp OMPL reaches (options.motion.attempts each, seeded by `next_seed`):
/// their grasps, pre-grasps and lifts, no new IK. `fails` as pick()'s.
ActionResult pickThrough(Simulator& sim, const std::string& agent, const std::string& object,
                         const std::vector<PickMotion>& goals, const PickOptions& options,
                         std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                         const std::function<bool()>& fails = {});

/// A pre-grasp configuration (all variables) for `grasp` in its IK branch: valid in `checker`,
/// and the approach from it to `at` (the grasp configuration), one joint-space segment that is
/// not collision checked, moves the tool straight in. From another branch (an IK restart after
/// the nearest pre-grasp collided) the approach would swing the hand through the object.
std::optional<Eigen::VectorXd> straightPreGrasp(const PlanningContext& context, const Agent& agent,
                                                const Grasp& grasp, const Eigen::VectorXd& at,
                                                CollisionChecker& checker, std::mt19937_64& rng);

/// Whether the joint-space segment from `from` to `to` keeps link `tool` within
/// `position_tolerance` (m) and `orientation_tolerance` (rad) of the straight line and the slerp
/// between its two end poses. The pick's approach to a grasp is such a segment, run without
/// a collision check: from a pre-grasp in another IK branch it would swing the hand through the
/// object instead of moving straight in.
bool movesToolStraight(const RobotModel& robot, int tool, const Eigen::VectorXd& from,
                       const Eigen::VectorXd& to, double position_tolerance = 0.02,
                       double orientation_tolerance = 0.1);

/// The states (all variables, `from` not included) that move the agent's tool frame straight by
/// `offset` (world frame), its orientation kept, in steps of at most `step` m, each IK solution
/// in the branch of the one before (movesToolStraight between neighbours, within
/// `tolerance` m of their line); nothing when IK loses the line. Not collision checked: a lift
/// off a support or a descent onto one is in contact.
std::optional<std::vector<Eigen::VectorXd>> straightToolPath(
    const PlanningContext& context, const Agent& agent, const Eigen::VectorXd& from,
    const Eigen::Vector3d& offset, double step, std::mt19937_64& rng, double tolerance = 0.02);

}  // namespace tamp::geometry
