#pragma once
// The dual-arm hand-over skill: an in-air exchange between two agents of one robot. The giver,
// holding the object, moves it to the hand-over position (OMPL, the object turned about its
// vertical as asked, or by the next turn where the arm has no pose for it or the taker no grasp
// with a straight pre-grasp of the object as held there) and holds still there;
// the taker plans to a side grasp of the object as it hangs there (the giver's arm is an obstacle
// of the taker's plan, self-collision), moves straight in, and takes it (Simulator::handOver); the
// giver opens its gripper and backs off (retreat.h). A failed exchange (the caller's failure draw)
// leaves the object with the giver.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/retreat.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct HandOverOptions {
  MotionOptions motion;
  /// The taker's side grasps of the object in the air: above the giver's fingers, which hold it
  /// at mid-height.
  GraspOptions grasp = [] {
    GraspOptions g;
    g.height = 0.07;
    return g;
  }();
  RetreatOptions retreat;  ///< the giver's back-off after the exchange (no plan home)
  /// rad about the vertical through the object's centre by which the giver turns it on its way
  /// to the hand-over position (0: as held), so that its hand is out of the taker's way.
  double giver_turn = 0.0;
  /// rad added to giver_turn, in order, while the giver's arm has no collision-free pose for the
  /// turn (its wrist's range, the table) or the taker no grasp there with a straight pre-grasp
  /// (the giver's fingers or arm across its way in): the first is the turn asked for.
  std::vector<double> turn_steps = {0.0, 0.4, -0.4, 0.8, -0.8};
  /// The taker's grasps of the object in the air, in order, each with its IK joints (valid in
  /// the checker given, which leaves the object out); empty: side grasps (`grasp` above),
  /// straight-on first. E.g. a rim grasp of a disk too wide for the gripper.
  std::function<std::vector<Grasp>(const PlanningContext&, const Body& object, const Agent& taker,
                                   std::mt19937_64& rng, CollisionChecker* checker)>
      taker_grasps;
};

/// Hands what `giver` holds to `taker` at `position` (world, where the object's centre is held).
ActionResult handOver(Simulator& sim, const std::string& giver, const std::string& taker,
                      const Eigen::Vector3d& position, const HandOverOptions& options,
                      std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                      bool fail = false);

}  // namespace tamp::geometry
