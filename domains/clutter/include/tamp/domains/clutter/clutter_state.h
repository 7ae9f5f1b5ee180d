#pragma once
// Where every object of a clutter instance is, and the primitive actions that change it. The
// simulated world (ground truth), the motion planner's in-the-loop simulation and the
// knowledge base's picture all use this one type, so every object is always accounted for:
// on the table, in storage, pushed aside, or in one hand.

#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_instance.h"

namespace tamp::domains::clutter {

enum class Location : std::uint8_t { kTable, kStorage, kPushedAside, kLeftHand, kRightHand };
const char* toString(Location location);
/// The location "in `arm`'s gripper".
inline Location handOf(Arm arm) {
  return arm == Arm::kLeft ? Location::kLeftHand : Location::kRightHand;
}

enum class PrimitiveKind : std::uint8_t { kGrasp, kPush, kPlaceInStorage, kHandOver, kLift };
const char* toString(PrimitiveKind kind);

/// One primitive: `kind` on `object` by `arm` (for a handover, the arm that gives).
struct Primitive {
  PrimitiveKind kind;
  ObjectId object;
  Arm arm;
};

class ClutterState {
 public:
  explicit ClutterState(const ClutterInstance& instance);

  Location location(ObjectId o) const;
  std::optional<ObjectId> held(Arm arm) const { return held_[static_cast<int>(arm)]; }
  /// No object that blocks `o` is still on the table.
  bool isFree(ObjectId o) const;
  /// Whether `p` can be executed in this state (its preconditions hold).
  bool applicable(const Primitive& p) const;
  /// applicable(p) without the blocking relation: the object is where `p` needs it and the
  /// hands are as `p` needs them. The geometric world executes what is possible and lets the
  /// geometry decide; the relation is the planners' model (and the knowledge base revises it).
  bool possible(const Primitive& p) const;
  /// Executes `p`; requires possible(p).
  void apply(const Primitive& p);
  /// Puts a held object back on the table (it left the hand outside any primitive's effect,
  /// e.g. a geometric hand-over that neither arm completed); the hand is then empty.
  void putOnTable(ObjectId o);
  /// Objects on the table that must leave before the target can be grasped (blockers first).
  std::vector<ObjectId> currentBlockingSet() const;
  /// Objects other than the target that left the table (stored, pushed aside or in a hand).
  std::size_t objectsRearranged() const;
  const ClutterInstance& instance() const { return *instance_; }
  /// The same locations over `instance`, which must have the same objects (the knowledge
  /// base's copy of the world's instance with its own blocking relation).
  ClutterState over(const ClutterInstance& instance) const;
  bool operator==(const ClutterState& other) const { return off_table_ == other.off_table_; }
  /// The objects whose location differs between this state and `other` (same instance), by id.
  std::vector<ObjectId> changedSince(const ClutterState& other) const;
  /// Every object's location, by object id.
  std::vector<Location> locations() const;

 private:
  void setLocation(ObjectId o, Location location);

  const ClutterInstance* instance_;
  // Only the objects off the table, sorted by id: a state costs what was moved, not the size of
  // the table, to copy and compare (the knowledge base and the loops copy it at every step).
  std::vector<std::pair<ObjectId, Location>> off_table_;
  std::optional<ObjectId> held_[2];  // by Arm
};

}  // namespace tamp::domains::clutter
