#pragma once
// The store skill: put the held object into the first free slot of an ordered list (a storage
// area laid out once, filled in order), so that a run's stores pack a storage area as densely as
// the hand allows and every slot's way in is planned for before the area fills up. Each slot is
// tried with the object turned about the vertical so that the hand comes to it straight from the
// arm's base, or nearly; the place itself is placeAt's (place.h). The caller retreats.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/scene/scene.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

/// Slots in `region` (footprint centres in its surface's plane, world frame) on arcs about
/// `centre` (e.g. the arm's base): the arcs of `radii` in the order given, `pitch` (m, a chord)
/// apart along each, in order of bearing about `centre`; a slot is kept when a disc of `margin`
/// about it lies in the region. Filled outer arc first, no slot's straight way in from `centre`
/// passes a stored object.
std::vector<Eigen::Vector2d> arcSlots(const Eigen::Vector2d& centre,
                                      const std::vector<double>& radii, double pitch,
                                      const Region& region, double margin);

struct StoreOptions {
  PlaceOptions place;
  int slots = 3;                 ///< free slots tried per store
  double slot_clearance = 0.01;  ///< m between footprints: a slot is taken when one comes closer
  /// rad about the vertical, added to the turn that brings the hand straight from the arm's base
  std::vector<double> turns{0.0, -0.4, 0.4};
};

/// A store's free motion planned before it is carried out (releaseAlong): the path to a release
/// configuration and its cost (joint-space length).
struct StoreMotion {
  std::vector<Eigen::VectorXd> path;
  double cost = 0.0;
};

/// The object poses a store tries: what `agent` holds in `context`, upright on `surface_z`, at
/// the first options.slots free slots of `slots`, each turned by options.turns; empty when the
/// hand is empty or no slot is free. An in-the-loop simulation plans to these (releasePoses).
std::vector<Eigen::Isometry3d> storePoses(const PlanningContext& context, const std::string& agent,
                                          const std::vector<Eigen::Vector2d>& slots,
                                          double surface_z, const StoreOptions& options);

/// Places what `agent` holds, upright on `surface_z`, at the first options.slots free slots of
/// `slots` (placeAt). NotHolding when the hand is empty; NoPlacePose when no slot is free.
ActionResult storeInSlots(Simulator& sim, const std::string& agent,
                          const std::vector<Eigen::Vector2d>& slots, double surface_z,
                          const StoreOptions& options, std::mt19937_64& rng,
                          const std::function<std::uint64_t()>& next_seed, bool fail);

}  // namespace tamp::geometry
