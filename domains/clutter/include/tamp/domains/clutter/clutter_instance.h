#pragma once
// A clutter-retrieval problem reduced to its blocking structure (the `symbolic` world of
// DESIGN.md): objects on a table seen from above, a target, the arm closest to each object, and
// for each object the objects that block its side-grasp corridor for that arm. Both planners read
// the same instance: TMP-IDAN through the knowledge base, the PDDL baseline through the problem
// written from it.
//
// The generator places discs (cylinders) and squares (boxes) without overlap on a table whose
// area grows with the number of objects (constant density, so hundreds or thousands of objects
// fit), the robot's two arms at the near edge. An object's corridor is the straight approach from
// the near edge to it, as wide as the object plus the gripper; every object nearer the edge that
// overlaps the corridor blocks it. Blockers are always nearer the edge, so the relation is acyclic.
// Large objects (too wide for the gripper) cannot be grasped, only pushed.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tamp/common/deadline.h"

namespace tamp::domains::clutter {

using ObjectId = std::uint32_t;

enum class Arm : std::uint8_t { kLeft, kRight };
const char* toString(Arm arm);
inline Arm otherArm(Arm arm) {
  return arm == Arm::kLeft ? Arm::kRight : Arm::kLeft;
}

struct ClutterObject {
  std::string name;
  double x = 0.0, y = 0.0;  ///< table frame: x to the robot's right, y away from the robot
  double radius = 0.0;      ///< half width
  bool box = false;         ///< box (else cylinder)
  bool large = false;       ///< too wide to grasp: can only be pushed
  Arm closest_arm = Arm::kLeft;
  double distance_to_arm = 0.0;  ///< to the closest arm's base
};

struct ClutterInstance {
  std::vector<ClutterObject> objects;
  ObjectId target = 0;
  double table_width = 0.0, table_depth = 0.0;
  /// blockers[o]: objects in o's grasp corridor for its closest arm, nearest to o first.
  std::vector<std::vector<ObjectId>> blockers;
  std::uint64_t seed = 0;
};

/// The geometric world's table area per object (m^2, GeometricClutterOptions::area_per_object):
/// about the paper's density, where 4 of 8 and 7.5 of 15 objects were re-arranged.
inline constexpr double kGeometricAreaPerObject = 0.008;

struct ClutterInstanceOptions {
  std::size_t objects = 8;
  std::uint64_t seed = 1;
  double large_fraction = 0.1;      ///< share of large (push-only) boxes
  double area_per_object = 0.015;   ///< m^2 of table per object (a 7.5 cm cylinder covers 0.004)
  double min_table_area = 0.3;      ///< m^2: small problems still get a 0.77 x 0.39 m table
  double gripper_clearance = 0.04;  ///< m added to an object's width for its corridor
  double max_graspable_radius = 0.045;
  /// The geometric world's clutter density (GeometricClutterOptions::area_per_object; 0: the
  /// fixed 0.36 x 0.9 m area); the symbolic generator does not read it.
  double geometric_area_per_object = kGeometricAreaPerObject;
  /// Generation throws DeadlinePassed past it: a large table's blocking relation grows like
  /// n^1.5 (a far object's corridor crosses about sqrt(n) others), 90 s at 10^6 objects.
  Deadline deadline{};
};

/// A seeded instance: the same options and seed give the same instance.
ClutterInstance generateClutterInstance(const ClutterInstanceOptions& options);

/// Recomputes `instance.blockers` from the object poses; throws DeadlinePassed past `deadline`.
void computeBlockers(ClutterInstance& instance, double gripper_clearance,
                     const Deadline& deadline = {});

/// Every object that has to leave the table before `object` can be grasped: the transitive
/// closure of the blocking relation over the objects `present` says are still on the table (all,
/// when not given), in an order that lists blockers first.
std::vector<ObjectId> blockingSet(const ClutterInstance& instance, ObjectId object,
                                  const std::function<bool(ObjectId)>& present = {});

}  // namespace tamp::domains::clutter
