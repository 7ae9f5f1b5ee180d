#pragma once
// The in-the-loop simulation of the geometric multi_clutter world (Workflow 1): a transition's
// primitives must apply in order on the state (the blocking relation), and its first grasp must
// have a geometric way in, in the simulator's scene now (the other robot where it stands, with
// what it holds): a side grasp whose IK solution touches nothing but the object and the world's
// pick options' approach to it from a pre-grasp, every state clear of everything (pick.h's
// pickGoal), the stages of the pick skill before its OMPL query. The OMPL motions themselves are
// planned when the world executes the primitives, and counted there. One query per primitive:
// `candidates` attempts when it passes, one when not.
//
// A grasp without a way in tells what was in the way (lastObstruction): the movable objects the
// arm, the open hand and the fingers meet at the least obstructed side grasp whose arm touches
// neither a fixed body, nor itself, nor the other robot (geometry's identifyArmObstruction, the
// one the clutter domain asks), which of them have a way in now themselves, what is in the way of
// those that have none, and which other objects on the table the robot has a way in to now. Its
// time counts as the robot's motion planning. Within one configuration of the world (until it
// executes anything) each object's way in and what is in its way are asked once per robot: the
// scene is the same, so is the answer, and asking every object on the table at every grasp
// without a way in is most of a run's in-the-loop time. A transition's own grasp is asked anew
// (other IK samples may find a way in), its answer kept for the others.

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "tamp/domains/multi_clutter/geometric_multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

class GeometricMultiClutterMotionPlanner final : public MultiClutterMotionPlanner {
 public:
  /// `world` must outlive the planner; `stats` are the world's (by robot).
  GeometricMultiClutterMotionPlanner(const GeometricMultiClutterWorld& world,
                                     std::vector<RobotMotionStats>& stats, int candidates = 2);
  int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state) override;
  std::optional<GraspObstruction> lastObstruction() const override { return obstruction_; }
  std::size_t attempts(RobotId r) const override { return stats_[r].attempts; }
  double seconds(RobotId r) const override { return stats_[r].seconds; }
  /// In-the-loop grasp queries that found no way in.
  std::size_t graspsWithoutWayIn() const { return no_way_in_; }
  /// Ways in and obstructions computed in the scene (not answered from this configuration's).
  std::size_t sceneQueries() const { return scene_queries_; }

 private:
  /// Whether robot `r` has a way in to `o` now (the header's stages of the pick skill).
  bool wayIn(RobotId r, ObjectId o, std::mt19937_64& rng) const;
  /// wayIn as answered in this configuration, else asked with `seed` (and kept).
  bool wayInNow(RobotId r, ObjectId o, std::uint64_t seed);
  /// The movable objects in the way of r's least obstructed grasp of `o` now, as wayInNow.
  const std::vector<ObjectId>& obstaclesNow(RobotId r, ObjectId o, std::uint64_t seed);
  /// What is in the way of grasp `p` now; `query` seeds it (the query's key).
  GraspObstruction inTheWay(const Primitive& p, std::uint64_t query);
  /// Forgets the answers of an earlier configuration (the world executed since).
  void forgetIfMoved();

  const GeometricMultiClutterWorld& world_;
  std::vector<RobotMotionStats>& stats_;
  int candidates_;
  std::map<std::pair<ObjectId, RobotId>, std::uint64_t> queries_;  // n-th query per key
  std::size_t no_way_in_ = 0;
  mutable std::size_t scene_queries_ = 0;
  std::optional<GraspObstruction> obstruction_;  // of the last simulate() without motion
  // Answers in the configuration after answered_at_ executions of the world.
  std::size_t answered_at_ = 0;
  std::map<std::pair<RobotId, ObjectId>, bool> way_in_now_;
  std::map<std::pair<RobotId, ObjectId>, std::vector<ObjectId>> obstacles_now_;
};

}  // namespace tamp::domains::multi_clutter
