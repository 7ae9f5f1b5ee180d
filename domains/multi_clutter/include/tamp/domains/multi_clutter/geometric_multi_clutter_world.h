#pragma once
// The `geometric` multi_clutter world: two Panda arms and the cylinders in geometry's Bullet
// Simulator (geometric_multi_clutter_scene.h), each primitive carried out by geometry's skills,
// one robot moving at a time; the MultiClutterState the loops read follows the simulator.
//
// Primitives (robot r):
// - grasp: the pick skill (side grasps, OMPL to a pre-grasp, checked straight approach, grasp,
//   lift), then OMPL, the object in hand and upright, to r's carry point (above its side of the
//   table, out of the other robot's way), first straight up above everything on the table when
//   the pick's lift left the object touching a neighbour. A pick that fails goes back to r's home
//   configuration.
// - store: the place skill onto the first free slots of r's safe space (the scene's safe_slots),
//   then the retreat skill home;
// - retrieve: the same into r's retrieval table: the target has left the workspace.
// Every motion is planned for r's arm alone in the team model, so the other robot, at its
// configuration and with what it holds, is an obstacle of it (robot_library.h, loadRobotTeam).
// After every state a path brings the robots to, the world checks in the simulator that the two
// robots do not touch (geometry's agentContacts); after every execution, that every object is
// where the state says: on the table, in r's gripper, on r's safe space or retrieval table
// (lost() lists those that are not: fallen, knocked off, dropped elsewhere).
// Failures: the clutter model's seeded draw per execution (symbolic_multi_clutter_world.h's
// failureKind): a failed grasp closes on nothing, a failed store or retrieval keeps the object
// in hand.
//
// Not thread safe (one simulator).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::domains::multi_clutter {

/// Motion-planning figures of one robot: the world's planning inside executions and the motion
/// planner's in-the-loop queries.
struct RobotMotionStats {
  double seconds = 0.0;
  std::size_t attempts = 0;
  void count(const geometry::ActionResult& r) {
    seconds += r.planning_time;
    attempts += static_cast<std::size_t>(r.plan_attempts);
  }
};

/// The skills plan with geometry's default OMPL planner (RRTConnect).
struct GeometricMultiClutterWorldOptions {
  double time_limit = 1.0;  ///< s per OMPL attempt (the paper's 1 s)
  int attempts = 3;         ///< OMPL attempts per goal
  Deadline deadline;        ///< no OMPL attempt runs past it
  /// The simulator's contacts keep resting objects where they stand
  /// (geometry::SimulatorOptions::steady_contacts). Bullet's defaults let the untouched
  /// cylinders creep, centimetres over the many executions of a large table, off its edge, and
  /// a run's outcome then depends on where the creep took them. Off only to compare with them.
  bool steady_contacts = true;
};

/// The simulator the world builds with `options` (a test's own simulator of the scene too).
geometry::SimulatorOptions simulatorOptions(const GeometricMultiClutterWorldOptions& options = {});

class GeometricMultiClutterWorld final : public MultiClutterWorld {
 public:
  /// `instance` and `scene` must outlive the world; `stats` (by robot) collects planning figures.
  GeometricMultiClutterWorld(const MultiClutterInstance& instance,
                             const GeometricMultiClutterScene& scene,
                             const clutter::FailureModel& failures, std::uint64_t seed,
                             std::vector<RobotMotionStats>& stats,
                             GeometricMultiClutterWorldOptions options = {});
  ~GeometricMultiClutterWorld() override;

  /// As MultiClutterWorld::execute, except that it throws only when `p` is not possible
  /// (MultiClutterState::possible): whether an object's way is clear is the simulator's to say,
  /// not the plane's blocking relation, which the knowledge base revises.
  bool execute(const Primitive& p) override;
  const MultiClutterState& state() const override { return state_; }

  const geometry::Simulator& simulator() const { return *sim_; }
  /// `observer` is told every state a commanded path brings the robots to, after the world's
  /// own check of it (the simulator has one waypoint observer: the world's).
  void observeWaypoints(std::function<void(const geometry::Simulator&)> observer) {
    waypoint_observer_ = std::move(observer);
  }
  const GeometricMultiClutterScene& scene() const { return scene_; }
  const GeometricMultiClutterWorldOptions& options() const { return options_; }
  /// The robots and the scene now, as the world's (exact) perception reads them.
  geometry::PlanningContext context() const;
  /// The pick skill's options, the in-the-loop simulation's too: the scene's side grasps, the
  /// approach from the pre-grasp in 1 cm Cartesian steps with every state checked (one
  /// joint-space segment, not checked, strays up to 2 cm off its line, and the fingers, opened
  /// 1 cm wider than the object, knock over a neighbour beside it).
  geometry::PickOptions pickOptions() const;
  /// States at which the two robots touched (none in a run that works), with the first pair.
  std::size_t robotContacts() const { return robot_contacts_; }
  const std::string& firstRobotContact() const { return first_contact_; }
  /// Objects that are not where the state says (see the header), in the order found.
  const std::vector<std::string>& lost() const { return lost_; }
  /// Failed executions by primitive and cause ("executed_grasp_no_plan", ..., "_drawn": the
  /// failure model's), and motions to the carry point or home that found no plan, by the last
  /// attempt's status ("carry_no_motion_invalid_start", "home_no_motion_timeout", ...), and
  /// lifts that left the held object touching a neighbour ("lift_left_contact", then lifted
  /// clear; "lift_clear_no_rise" too when no rise IK follows ends clear): the run record's
  /// mp_failures.
  const std::map<std::string, std::size_t>& failureCauses() const { return failure_causes_; }

 private:
  geometry::ActionStatus pick(RobotId r, ObjectId o, bool fail);
  /// The place skill into `region` (the retrieval table).
  geometry::ActionStatus place(RobotId r, const geometry::Region& region, bool fail);
  /// The place skill onto the first free slots of r's safe space.
  geometry::ActionStatus store(RobotId r, bool fail);
  /// Counts a place's figures and, when it put the object down, retreats home.
  geometry::ActionStatus retreatAfter(RobotId r, const geometry::ActionResult& res);
  geometry::PlaceOptions placeOptions() const;
  /// OMPL to r's carry point when it holds an object, else to its home configuration; false
  /// when no plan was found (it stays where it is).
  bool goHome(RobotId r);
  /// Before r puts down what it holds: when the pick's way to the carry point found no motion
  /// (the hand still among the objects on the table), it is planned again (new seeds), since the
  /// place skill's ways to the spots start where the hand is.
  void carryIfNotThere(RobotId r);
  /// When what r holds touches something movable (the pick's lift left it among its
  /// neighbours), it rises above everything on the table (geometry's liftClear skill: a pick's
  /// lift, one unchecked joint-space segment, can leave the held cylinder touching a neighbour,
  /// and every motion from there starts in collision).
  void liftClear(RobotId r);
  void checkRobotContacts(const geometry::Simulator& sim);
  void checkAccounting();
  geometry::MotionOptions motion(bool allow_start_contacts) const;
  /// A seed of this execution's stream `name` (its n-th draw).
  std::uint64_t nextSeed(const char* name);

  const MultiClutterInstance& instance_;
  const GeometricMultiClutterScene& scene_;
  GeometricMultiClutterWorldOptions options_;
  std::vector<RobotMotionStats>& stats_;
  MultiClutterState state_;
  clutter::FailureDraws draws_;
  std::unique_ptr<geometry::Simulator> sim_;
  std::map<std::pair<Primitive::Kind, ObjectId>, std::uint64_t> executions_of_;
  std::uint64_t exec_key_ = 0, exec_draws_ = 0;
  std::size_t robot_contacts_ = 0;
  std::string first_contact_;
  std::vector<std::string> lost_;
  std::map<std::string, std::size_t> failure_causes_;
  std::function<void(const geometry::Simulator&)> waypoint_observer_;
};

}  // namespace tamp::domains::multi_clutter
