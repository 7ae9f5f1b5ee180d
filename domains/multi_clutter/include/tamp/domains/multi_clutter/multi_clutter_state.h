#pragma once
// Where every object of a multi_clutter instance is, and the primitives that change it: a robot
// grasps an object whose obstacles (for that robot) have all left the table, stores a held
// re-arranged object in its safe space outside the workspace, or retrieves a held target (takes
// it out of the workspace; its hand is free again). The world, the motion planner's in-the-loop
// simulation and the knowledge base share this type, so every object is always accounted for:
// on the table, in one hand, in one robot's safe space, or retrieved by one robot.

#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_instance.h"

namespace tamp::domains::multi_clutter {

struct Location {
  enum class Kind : std::uint8_t { kTable, kHand, kSafeSpace, kRetrieved };
  Kind kind = Kind::kTable;
  RobotId robot = 0;  ///< whose hand, safe space or retrieval (not for kTable)
  bool operator==(const Location&) const = default;
};
const char* toString(Location::Kind kind);

struct Primitive {
  enum class Kind : std::uint8_t { kGrasp, kStore, kRetrieve };
  Kind kind;
  ObjectId object;
  RobotId robot;
};
const char* toString(Primitive::Kind kind);

class MultiClutterState {
 public:
  explicit MultiClutterState(const MultiClutterInstance& instance);

  Location location(ObjectId o) const { return locations_[o]; }
  bool onTable(ObjectId o) const { return locations_[o].kind == Location::Kind::kTable; }
  std::optional<ObjectId> held(RobotId r) const { return held_[r]; }
  /// No obstacle of `o` for robot `r` is still on the table (and r can grasp o at all).
  bool isFree(RobotId r, ObjectId o) const;
  /// The preconditions of `p` hold (for a grasp: the blocking relation too).
  bool applicable(const Primitive& p) const;
  /// applicable(p) without the blocking relation (what a retry needs to know).
  bool possible(const Primitive& p) const;
  /// Executes `p`; requires possible(p).
  void apply(const Primitive& p);
  /// Non-target objects that left the table (stored or in a hand).
  std::size_t objectsRearranged() const;
  /// Non-target objects robot `r` took off the table (in its safe space or its hand).
  std::size_t rearrangedBy(RobotId r) const;
  /// Every target retrieved or in a hand.
  bool allTargetsGrasped() const;
  const MultiClutterInstance& instance() const { return *instance_; }
  /// The same locations over `instance`, which must have the same objects and robots (the
  /// knowledge base's relation, which grows with what the motion level finds in the way).
  MultiClutterState over(const MultiClutterInstance& instance) const;
  const std::vector<Location>& locations() const { return locations_; }
  bool operator==(const MultiClutterState& other) const { return locations_ == other.locations_; }

 private:
  const MultiClutterInstance* instance_;
  std::vector<Location> locations_;
  std::vector<std::optional<ObjectId>> held_;  // by robot
};

}  // namespace tamp::domains::multi_clutter
