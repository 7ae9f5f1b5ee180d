#pragma once
// The `geometric` clutter world: the ground truth is geometry's Bullet Simulator, each
// primitive is carried out by one of geometry's skills (geometry/skills/), and the ClutterState
// the loops read is what the simulator's object accounting says. The world is the table from
// primitives to skills below, plus its accounting (failure draws, seeds, figures).
//
// Primitives:
// - grasp: the pick skill with the object's closest arm: the plans the motion planner's
//   simulation offered (offerPicks), cheapest first, without planning again; planned and
//   executed by the skill when none was offered for this configuration.
// - place_in_storage: the store skill by the right arm into the storage area's first free slots
//   (GeometricClutterScene::storage_slots), then the retreat skill back to the start
//   configuration.
// - hand_over, `in_air` (the default, the paper's): geometry's dual-arm skill (hand_over.h): the
//   giver brings the object above the hand-over spot, the taker grasps it from the side there,
//   the giver lets go and both arms go back to the start configuration. A failed exchange (its
//   failure draw) leaves the object with the giver. When the exchange has no motion (no grasp
//   of the taker, no plan of either arm), the object goes through the spot as below: an object
//   that one arm cannot give to the other in the air is handed over on the table, where the
//   taker has other approaches (and, were it to fail every time, ends on the table rather
//   than in a loop of exchanges that cannot start).
// - hand_over, `spot`: through the hand-over spot on the table both arms reach: the
//   giving arm places the object on it (planned, executed) and retreats, the taking arm picks it
//   up (twice at most). If it cannot, the giver takes it back (twice at most); if neither does,
//   the object stays on the spot: it is on the table again (free, graspable).
// - push (large objects): the push-by-sweep skill (planPushes' sideways fingertip sweeps, with
//   the instance's blocking test as its callback: a push out of the whole 5.2.1 triangle of what
//   the object blocks if there is one, else out of one feasible grasp angle's strip), then the
//   retreat skill. The pushes the motion planner's simulation offered (offerPushes) execute
//   first, cheapest first, without planning again; planned by the skill when none was offered
//   for this configuration or the arm is not where they start. It succeeded when the
//   simulator says that nothing fell or tipped, the object stands on the table, moved, and no
//   longer blocks (stillBlocks); then the object is kPushedAside, else it stays on the table.
// - lift: the pick already lifts; nothing to do.
// misplaced() lists an object that was released but did not come to rest in the storage area.
// Failures (clutter_failures.h): one draw per execution, per (seed, kind, object, n-th
// execution), as in the symbolic world; each pick inside a hand-over draws the grasp failure of
// the object's next grasp. A failed grasp closes on nothing, a failed place leaves the object in
// hand, a failed push sweeps past the object.
// An object that the simulator says fell (or was knocked off its support) is reported by
// fallen(); its ClutterState location stays the last one known (the type has no "fallen").
//
// Not thread safe (one simulator).

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/simulation/scene_perception.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/offered_motions.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/push_by_sweep.h"
#include "tamp/geometry/skills/skill_result.h"
#include "tamp/geometry/skills/store.h"

namespace tamp::domains::clutter {

/// Why in-the-loop grasp and push queries found no motion: one count per failed query, by the
/// first stage that rejected it (what a stalled run's record says).
struct GeometricMotionFailures {
  std::size_t no_grasp_ik = 0;        ///< no side grasp with a collision-free IK solution
  std::size_t invalid_start = 0;      ///< the robot's current configuration is in collision
  std::size_t invalid_pre_grasp = 0;  ///< no valid configuration at the pre-grasp (hover) poses
  std::size_t no_path = 0;            ///< OMPL found no path within its time bound
  std::size_t push_rejected = 0;      ///< no push passed push_by_sweep.h's checks
  std::size_t no_place_pose = 0;      ///< no free storage slot with a release pose to plan to
};

/// Motion-planning figures shared by the world (planning inside executions) and the motion
/// planner (in-the-loop simulation): time and attempts, as the run record reports.
struct GeometricMotionStats {
  double seconds = 0.0;
  std::size_t attempts = 0;
  std::uint64_t collision_checks = 0;
  GeometricMotionFailures failures;  ///< of the motion planner's queries
  /// One query: its goal IK and OMPL time, checks and one attempt.
  void count(const geometry::PlanResult& r) {
    seconds += r.ik_time + r.planning_time;
    ++attempts;
    collision_checks += r.collision_checks;
  }
  /// The planning figures of one skill's execution.
  void count(const geometry::ActionResult& r) {
    seconds += r.planning_time;
    attempts += static_cast<std::size_t>(r.plan_attempts);
    collision_checks += r.collision_checks;
  }
};

struct GeometricWorldOptions {
  double time_limit = 1.0;  ///< s per OMPL attempt (the paper's 1 s)
  int attempts = 3;         ///< OMPL attempts per grasp / place pose at execution
  /// The OMPL planner of in-the-loop queries (MotionPlanner::plannerNames()): the paper's RRT,
  /// or RRTConnect.
  std::string planner = "RRT";
  Deadline deadline;  ///< the run's overall deadline: no OMPL attempt runs past it
  /// How a hand-over is carried out: "in_air" (the dual-arm exchange, through the spot when it
  /// has no motion) or "spot" (header).
  std::string hand_over = "in_air";
  /// The simulator's contacts: geometry::SimulatorOptions::steady_contacts (untouched objects
  /// do not creep) when true, Bullet's defaults when false.
  bool steady_contacts = false;
};

/// Throws std::invalid_argument unless `name` is a hand-over way of GeometricWorldOptions (the
/// world's constructor checks its options with it).
void checkHandOverWay(const std::string& name);

class GeometricClutterWorld final : public ClutterWorld {
 public:
  /// m between an object placed on the hand-over spot and every other object: room for the
  /// taker's open fingers (1 cm from the object, 1 cm thick) and a margin.
  static constexpr double kHandOverRoom = 0.04;

  /// `scene` (and its instance) must outlive the world; `stats` collects planning figures.
  GeometricClutterWorld(const GeometricClutterScene& scene, const FailureModel& failures,
                        std::uint64_t seed, GeometricMotionStats& stats,
                        GeometricWorldOptions options = {});
  ~GeometricClutterWorld() override;

  bool execute(const Primitive& p) override;
  const ClutterState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failed_; }

  /// The in-the-loop simulation's plans of grasp `p` from the current configuration, cheapest
  /// first (FBT): the next executions of `p` carry them out in this order, without planning
  /// again, while the configuration is the one they were planned in (a failed pick backs off
  /// along its path to it). Replaces any plans offered before.
  void offerPicks(const Primitive& p, std::vector<geometry::PickMotion> motions);
  /// The offered plans not yet executed, cheapest first (empty when none apply any more).
  std::vector<geometry::PickMotion> offeredPicks() const {
    return offered_picks_.pending(executions_);
  }
  /// How many offered plans of grasp `p` the next executions would carry out (0: none).
  std::size_t picksOfferedFor(const Primitive& p) const {
    return offered_picks_.pending({p.object, p.arm}, executions_).size();
  }
  /// The pick motions the grasp executions carried out from offered plans, in order (what
  /// tests compare with the plans offered).
  const std::vector<geometry::PickMotion>& executedPicks() const { return executed_picks_; }
  /// The same for push `p` (its free motion to the hover pose planned, push_by_sweep.h): the
  /// next executions of `p` carry them out in this order while the configuration is the one
  /// they were planned in (a push whose fingertips slipped past the object moved nothing) and
  /// the arm is back where they start.
  void offerPushes(const Primitive& p, std::vector<geometry::PlannedPush> pushes);
  std::vector<geometry::PlannedPush> offeredPushes() const {
    return offered_pushes_.pending(executions_);
  }
  const std::vector<geometry::PlannedPush>& executedPushes() const { return executed_pushes_; }
  /// The same for the store of the object the right arm holds (its free motion to a release
  /// pose of the first free storage slots): executed in this order while the configuration is
  /// the one they were planned in (a place that slipped moved nothing).
  void offerStores(const Primitive& p, std::vector<geometry::StoreMotion> stores);
  std::vector<geometry::StoreMotion> offeredStores() const {
    return offered_stores_.pending(executions_);
  }
  const std::vector<geometry::StoreMotion>& executedStores() const { return executed_stores_; }
  /// What a store tries (geometry::storeInSlots), with the world's motion options.
  geometry::StoreOptions storeOptions() const;

  /// Objects the simulator reports fallen (off every fixed body and not held).
  std::vector<std::string> fallen() const;
  /// Objects released over the storage area that did not come to rest in it.
  const std::vector<std::string>& misplaced() const { return misplaced_; }
  const geometry::Simulator& simulator() const { return *sim_; }
  /// The pushes of `o` by `arm` the world would try now (push_by_sweep.h), best first.
  std::vector<geometry::PushMotion> pushes(Arm arm, ObjectId o, std::uint64_t salt) const;
  /// When pushes() finds none: the objects on the least obstructed push paths
  /// (pushPathObstructions), instance ids.
  std::vector<std::vector<ObjectId>> pushObstructions(Arm arm, ObjectId o) const;
  /// The instance ids of the objects named, in the order given (unknown names skipped).
  std::vector<ObjectId> objectIds(const std::vector<std::string>& names) const;
  /// Is `o`, where `scene` has it, still in the way of an object the retrieval still needs (the
  /// target or its blocking set on the table) that the instance lists it as a blocker of: does
  /// it meet the approach strip of every feasible grasp angle of that object (the .cpp)?
  bool stillBlocks(ObjectId o, const geometry::Scene& scene) const;
  /// The instance's blocking test on those objects in `scene` (5.2.1's whole triangle and the
  /// arm's collisions), without its nearer-the-arm rule: the push's first choice of end pose.
  bool inTriangle(ObjectId o, const geometry::Scene& scene) const;
  const GeometricClutterScene& scene() const { return scene_; }
  const GeometricWorldOptions& options() const { return options_; }
  /// The robot, its held objects and the scene now, as the world's perception reads them (exact:
  /// no noise); what in-the-loop queries plan in.
  geometry::PlanningContext context() const {
    return geometry::PlanningContext::observe(*sim_, geometry::CollisionBackend::Fcl, &perception_);
  }

 private:
  /// `fail`: the failure the world drew for this execution, carried out in the simulator.
  bool pick(Arm arm, ObjectId o, bool fail);
  /// The next offered plan of grasp `p`, carried out; nothing when none applies.
  std::optional<bool> pickAsPlanned(const Primitive& p, bool fail);
  /// `spot_clearance`: between the spot and the other objects (PlaceOptions).
  bool place(const std::string& agent, const geometry::Region& region, bool fail,
             double spot_clearance = geometry::PlaceOptions{}.spot_clearance);
  /// The store of `p` by the right arm into the storage area's first free slots (an offered plan,
  /// else the store skill), then retreat.
  bool store(const Primitive& p, bool fail);
  bool handOver(const Primitive& p, bool fail);
  /// The hand-over through the spot on the table (header).
  bool handOverViaSpot(const Primitive& p);
  /// The dual-arm exchange above the hand-over spot (header): Done, or why not.
  geometry::ActionStatus handOverInAir(const Primitive& p, bool fail);
  bool isBox(ObjectId o) const;
  /// The hand-over's place of a box: on the spot, a face square to the taker's shoulder (.cpp).
  bool placeBoxFacing(Arm giver, Arm taker);
  bool push(const Primitive& p, bool fail);
  /// The next offered plan of push `p` that can start now (its offer dropped when none applies).
  std::optional<geometry::PlannedPush> nextOfferedPush(const Primitive& p);
  bool pushSucceeded(ObjectId o, const std::vector<geometry::ObjectState>& before) const;
  /// Backs `agent` off and home; `open_gripper` as geometry::RetreatOptions (not after a push).
  void retreat(const std::string& agent, bool open_gripper = true);
  /// After a pick, plan out of its contacts: its lift and IK steps are not collision checked and
  /// can leave the simplified Baxter in a self contact its SRDF does not disable.
  geometry::MotionOptions motion(bool allow_start_contacts = true) const;

  const GeometricClutterScene& scene_;
  GeometricWorldOptions options_;
  GeometricMotionStats& stats_;
  ClutterState state_;
  FailureDraws draws_;
  std::unique_ptr<geometry::Simulator> sim_;
  mutable geometry::ScenePerception perception_;  ///< exact; observing draws no noise
  // The seeds of an execution are functions of (run seed, kind, object, n-th execution of them),
  // set at the start of each execution: two planners executing the same primitive at the same
  // point meet the same motions.
  std::mt19937_64 pick_rng_;         ///< grasps and IK of the picks of this execution
  geometry::SeedStream pick_seeds_;  ///< OMPL seeds of the picks of this execution
  geometry::SeedStream exec_seeds_;  ///< the other queries of this execution (the .cpp names them)
  std::uint64_t exec_key_ = 0;
  std::map<std::pair<PrimitiveKind, ObjectId>, std::uint64_t> executions_of_;
  geometry::SeedStream seeds_;  ///< keyed seeds of the run (at: per object, per salt)
  /// Offers by (object, arm), in the configuration numbered by executions_.
  using OfferKey = std::pair<ObjectId, Arm>;
  geometry::OfferedMotions<OfferKey, geometry::PickMotion> offered_picks_;
  std::vector<geometry::PickMotion> executed_picks_;
  geometry::OfferedMotions<OfferKey, geometry::PlannedPush> offered_pushes_;
  geometry::OfferedMotions<ObjectId, geometry::StoreMotion> offered_stores_;
  std::vector<geometry::StoreMotion> executed_stores_;
  std::vector<geometry::PlannedPush> executed_pushes_;
  std::vector<std::string> misplaced_;
  std::size_t executions_ = 0;
  std::size_t failed_ = 0;
};

}  // namespace tamp::domains::clutter
