#pragma once
// The righting skill: a box lying on one of its long sides (toppled) is still a box. It is picked
// from above with a grasp square to its faces (rightingGrasps: the fingers across its horizontal
// short axis, at its middle), lifted, and put down standing on its end, its longest axis up: the
// quarter turn about the closing axis makes the grip a level side grasp of the upright box, which
// the arm reaches as it reaches every upright one. The spot's yaw brings the hand in along the
// bearing from the arm's base to the spot (then turned by the place's yaws), so that it backs off
// toward the robot. The caller retreats (retreat.h) or, when the place failed, puts the box down.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct RightingOptions {
  PickOptions pick;    ///< motion, lift, steps and grasp options; its grasps are the skill's
  PlaceOptions place;  ///< the place onto the spots; its yaws turn the box from the bearing
};

/// Rights `object` with `agent`: picks it with a righting grasp, then places it standing on its
/// end at one of `spots` (world points for the centre of its bottom face, in order). NoGrasp when
/// it does not lie on a long side (or the hand is full); the pick's status when the pick fails;
/// the place's when the place does (the box then still in the hand).
ActionResult rightBox(Simulator& sim, const std::string& agent, const std::string& object,
                      const std::vector<Eigen::Vector3d>& spots, const RightingOptions& options,
                      std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed);

}  // namespace tamp::geometry
