#pragma once
// Where every disk of a Tower of Hanoi instance is, and the primitives that change it: pick the
// top disk of a rod with one arm, place the held disk on a rod, hand the held disk to the other
// arm. The symbolic world (ground truth), the motion planner's in-the-loop simulation and the
// knowledge base all use this one type, so every disk is always accounted for: on one rod or in
// one hand. Disks are numbered by size, 0 the smallest; rods 0, 1, 2 (the paper's rods 1-3).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tamp::domains::hanoi {

inline constexpr int kRods = 3;
/// The most disks a scene is derived for (4,095 moves at the optimum).
inline constexpr int kMaxDisks = 12;

enum class Arm : std::uint8_t { kLeft, kRight };
const char* toString(Arm arm);
inline Arm otherArm(Arm arm) {
  return arm == Arm::kLeft ? Arm::kRight : Arm::kLeft;
}

enum class PrimitiveKind : std::uint8_t { kPick, kPlace, kHandOver };
const char* toString(PrimitiveKind kind);

/// `kind` by `arm` at rod `rod` (pick: the rod's top disk; place: onto the rod; hand-over: `arm`
/// gives the disk it holds to the other arm, `rod` unused).
struct Primitive {
  PrimitiveKind kind;
  Arm arm;
  int rod = 0;
  bool operator==(const Primitive&) const = default;
};
std::string toString(const Primitive& p);

/// How a held disk is held: picked from a rod by the arm holding it, or taken from the other arm
/// in a hand-over (the taker's grasp: another hold than any pick's, so a place without motion in
/// one grip may have one in the other).
enum class Grip : std::uint8_t { kPicked, kTaken };
const char* toString(Grip grip);
/// The grip of the held disk after `p`: picked after a pick, taken after a hand-over, `grip`
/// otherwise.
std::optional<Grip> gripAfter(std::optional<Grip> grip, const Primitive& p);

/// A move of the puzzle: the top disk of rod `from` onto rod `to`.
struct Move {
  int from = 0;
  int to = 0;
  bool operator==(const Move&) const = default;
};

class HanoiState {
 public:
  /// `disks` disks stacked on rod `start`, the largest at the bottom.
  HanoiState(int disks, int start);
  /// A configuration as read from a world (each rod bottom to top, each hand's disk); it may
  /// break the puzzle's rules: consistent() says.
  HanoiState(int disks, std::array<std::vector<int>, kRods> rods, std::optional<int> left,
             std::optional<int> right);

  int disks() const { return disks_; }
  /// Disks on `rod`, bottom to top.
  const std::vector<int>& rod(int r) const { return rods_[static_cast<std::size_t>(r)]; }
  int height(int r) const { return static_cast<int>(rod(r).size()); }
  std::optional<int> top(int r) const;
  std::optional<int> held(Arm arm) const { return held_[static_cast<int>(arm)]; }
  bool handsFree() const { return !held_[0] && !held_[1]; }
  /// Whether `p` can be executed (preconditions of the puzzle, not of geometry): a pick needs
  /// both hands free (one disk off the rods at a time) and a disk on the rod; a place needs the
  /// disk in that hand and the rod's top larger (or the rod empty); a hand-over needs the disk in
  /// the giving hand and the other hand free.
  bool possible(const Primitive& p) const;
  /// Executes `p`; requires possible(p).
  void apply(const Primitive& p);
  /// The move is legal: a disk on `from`, and `to` empty or its top larger.
  bool legal(Move m) const;
  /// Every disk is on rod `r` (the goal when r is the goal rod).
  bool allOn(int r) const { return height(r) == disks_; }
  /// Every disk on one rod in decreasing size, each rod ordered, every disk exactly once.
  bool consistent() const;
  bool operator==(const HanoiState& other) const = default;
  /// A compact key of the configuration (which rod or hand each disk is on).
  std::string key() const;

 private:
  int disks_;
  std::array<std::vector<int>, kRods> rods_;
  std::optional<int> held_[2];
};

}  // namespace tamp::domains::hanoi
