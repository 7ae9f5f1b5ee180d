#pragma once
// The dual-arm hand-over skill: an in-air exchange between two agents of one robot. The giver,
// holding the object, moves it to the hand-over position (OMPL, the object keeping its
// orientation) and holds still there; the taker plans to a side grasp of the object as it hangs
// there (the giver's arm is an obstacle of the taker's plan, self-collision), moves straight in,
// and takes it (Simulator::handOver); the giver opens its gripper and backs off (retreat.h).
// A failed exchange (the caller's failure draw) leaves the object with the giver.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <string>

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
};

/// Hands what `giver` holds to `taker` at `position` (world, where the object's centre is held).
ActionResult handOver(Simulator& sim, const std::string& giver, const std::string& taker,
                      const Eigen::Vector3d& position, const HandOverOptions& options,
                      std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                      bool fail = false);

}  // namespace tamp::geometry
