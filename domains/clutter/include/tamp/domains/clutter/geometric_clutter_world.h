#pragma once
// The `geometric` clutter world: the ground truth is geometry's Bullet Simulator, primitives are
// carried out by geometry's ActionExecutor (side grasps -> IK -> OMPL RRTConnect attempts with a
// per-attempt time bound -> execution in Bullet) or planned here, and the ClutterState the loops
// read is what the simulator's object accounting says.
//
// Primitives:
// - grasp: ActionExecutor::pick with the object's closest arm (planned and executed).
// - place_in_storage: by the right arm into the storage area on the table (planned here, below).
// - hand_over: NOT a dual-arm motion. Modelled through a hand-over spot on the table both arms
//   reach: the giving arm places the object on it (planned, executed) and retreats, the taking
//   arm picks it up (twice at most). If it cannot, the giver takes it back (twice at most); if
//   neither does, the object stays on the spot: it is on the table again (free, graspable).
// - push (large objects): geometric_push.h plans sideways fingertip sweeps; OMPL to the hover
//   pose, the sweep slowly by contact in Bullet, retreat. It succeeded when the simulator says
//   that nothing fell or tipped, the object stands on the table, moved, and no longer blocks
//   (stillBlocks); then the object is kPushedAside, else it stays on the table (push again).
// - lift: the executor already lifts after a grasp; nothing to do.
// Place is planned here (OMPL to a tool pose above a free spot of the region, release, settle,
// retreat home). misplaced() lists an object that was released but did not come to rest in the
// storage area.
// Failures (clutter_failures.h): one draw per execution, per (seed, kind, object, n-th
// execution), as in the symbolic world; each pick inside a hand-over draws the grasp failure of
// the object's next grasp. A failed grasp closes on nothing, a failed place leaves the object in
// hand, a failed push sweeps past the object.
// An object that the simulator says fell (or was knocked off its support) is reported by
// fallen(); its ClutterState location stays the last one known (the type has no "fallen").
//
// Not thread safe (one simulator, one executor).

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_push.h"
#include "tamp/domains/clutter/symbolic_clutter_world.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/simulation/action_executor.h"
#include "tamp/geometry/simulation/failure_model.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::domains::clutter {

/// Why in-the-loop grasp and push queries found no motion: one count per failed query, by the
/// first stage that rejected it (what a stalled run's record says).
struct GeometricMotionFailures {
  std::size_t no_grasp_ik = 0;        ///< no side grasp with a collision-free IK solution
  std::size_t invalid_start = 0;      ///< the robot's current configuration is in collision
  std::size_t invalid_pre_grasp = 0;  ///< no valid configuration at the pre-grasp (hover) poses
  std::size_t no_path = 0;            ///< OMPL found no path within its time bound
  std::size_t push_rejected = 0;      ///< no push passed geometric_push.h's checks
};

/// Motion-planning figures shared by the world (planning inside executions) and the motion
/// planner (in-the-loop simulation): OMPL solve time and attempts, as the run record reports.
struct GeometricMotionStats {
  double seconds = 0.0;
  std::size_t attempts = 0;
  std::uint64_t collision_checks = 0;
  GeometricMotionFailures failures;  ///< of the motion planner's queries
  /// One OMPL query: its time, checks and one attempt.
  void count(const geometry::PlanResult& r) {
    seconds += r.planning_time;
    ++attempts;
    collision_checks += r.collision_checks;
  }
};

struct GeometricWorldOptions {
  double time_limit = 1.0;  ///< s per OMPL attempt (the paper's 1 s)
  int attempts = 3;         ///< OMPL attempts per grasp / place pose at execution
};

class GeometricClutterWorld final : public ClutterWorld {
 public:
  /// `scene` (and its instance) must outlive the world; `stats` collects planning figures.
  GeometricClutterWorld(const GeometricClutterScene& scene, const FailureModel& failures,
                        std::uint64_t seed, GeometricMotionStats& stats,
                        GeometricWorldOptions options = {});
  ~GeometricClutterWorld() override;

  bool execute(const Primitive& p) override;
  const ClutterState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failed_; }

  /// Objects the simulator reports fallen (off every fixed body and not held).
  std::vector<std::string> fallen() const;
  /// Objects released over the storage area that did not come to rest in it.
  const std::vector<std::string>& misplaced() const { return misplaced_; }
  const geometry::Simulator& simulator() const { return *sim_; }
  /// The pushes of `o` by `arm` the world would try now (geometric_push.h), best first.
  std::vector<PushMotion> pushes(Arm arm, ObjectId o, std::uint64_t salt) const;
  /// When pushes() finds none: the objects on the least obstructed push paths
  /// (pushPathObstructions), instance ids.
  std::vector<std::vector<ObjectId>> pushObstructions(Arm arm, ObjectId o) const;
  /// The instance ids of the objects named, in the order given (unknown names skipped).
  std::vector<ObjectId> objectIds(const std::vector<std::string>& names) const;
  /// The instance's blocking test in `scene` without its nearer-the-arm rule: is `o` still in
  /// the way of an object the retrieval still needs (the target or its blocking set on the
  /// table) that the instance lists it as a blocker of?
  bool stillBlocks(ObjectId o, const geometry::Scene& scene) const;
  const GeometricClutterScene& scene() const { return scene_; }
  const GeometricWorldOptions& options() const { return options_; }

 private:
  /// `fail`: the failure the world drew for this execution, carried out in the simulator.
  bool pick(const std::string& agent, ObjectId o, bool fail);
  bool place(const std::string& agent, const geometry::Region& region, bool fail);
  bool handOver(const Primitive& p);
  bool push(Arm arm, ObjectId o, bool fail);
  bool pushSucceeded(ObjectId o, const std::vector<geometry::ObjectState>& before) const;
  void account(const geometry::ActionResult& r);
  void retreat(const std::string& agent);
  geometry::CollisionWorld planningWorld() const;

  const GeometricClutterScene& scene_;
  GeometricWorldOptions options_;
  GeometricMotionStats& stats_;
  ClutterState state_;
  FailureDraws draws_;
  geometry::FailureModel executor_failures_;  ///< set per pick to what draws_ decided
  std::unique_ptr<geometry::Simulator> sim_;
  std::unique_ptr<geometry::ActionExecutor> executor_;
  std::vector<std::string> misplaced_;
  std::uint64_t retreats_ = 0;
  std::size_t executions_ = 0;
  std::size_t failed_ = 0;
};

/// The in-the-loop simulation of Workflow 1 on geometry: the symbolic preconditions of every
/// primitive (the blocking relation comes from geometry, so a blocked object has no motion), and
/// for a grasp or a push real OMPL queries in the world's current scene: `candidates`
/// RRTConnect attempts (distinct seeds, time bound per attempt, timedPlannerTerminationCondition
/// inside geometry's MotionPlanner) from the robot's current state to the object's pre-grasp
/// poses, or to the hover configurations of the pushes the world would try; the solved ones are
/// the candidate motions (0: no motion). A query without motion tells what was in the way
/// (lastObstruction): for a grasp, the objects the arm touches at its best grasp angle now
/// (geometry/arm_obstruction.h); for a push, the objects on its least obstructed path. That
/// reasoning is geometric and its time counts as motion planning.
class GeometricClutterMotionPlanner final : public ClutterMotionPlanner {
 public:
  GeometricClutterMotionPlanner(const GeometricClutterWorld& world, GeometricMotionStats& stats,
                                int candidates = 2);
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override;
  std::size_t attempts() const override { return stats_.attempts; }
  double seconds() const override { return stats_.seconds; }
  std::map<std::string, std::size_t> failureCounts() const override;
  std::optional<MotionObstruction> lastObstruction() const override { return obstruction_; }

 private:
  /// The world's scene now, the held objects attached.
  geometry::CollisionWorld currentWorld() const;
  /// Side grasps of `o` by `arm` from `start` whose IK solutions touch nothing but `o`.
  std::vector<geometry::Grasp> freeGrasps(ObjectId o, Arm arm, const Eigen::VectorXd& start,
                                          std::mt19937_64& rng) const;
  /// The graspable objects of `ways`: by their closest arm, a collision-free grasp and a valid
  /// pre-grasp configuration now (the stages of a grasp query before OMPL).
  std::vector<ObjectId> graspableNow(const std::vector<std::vector<ObjectId>>& ways) const;
  bool hasValidPreGrasp(const std::vector<geometry::Grasp>& grasps, const geometry::Agent& agent,
                        const Eigen::VectorXd& start, std::mt19937_64& rng) const;
  /// What the arm meets at its best grasp angle of p.object now (arm_obstruction.h).
  MotionObstruction armObstruction(const Primitive& p, const Eigen::VectorXd& start,
                                   std::mt19937_64& rng);
  int planGrasp(const Primitive& p);
  int planPush(const Primitive& p);
  /// Counts the failure of a query whose attempts all ended in `status` (not Solved).
  void countFailure(geometry::PlanStatus status);
  const GeometricClutterWorld& world_;
  GeometricMotionStats& stats_;
  int candidates_;
  std::uint64_t query_ = 0;
  std::optional<MotionObstruction> obstruction_;  // of the last simulate() without motion
};

}  // namespace tamp::domains::clutter
