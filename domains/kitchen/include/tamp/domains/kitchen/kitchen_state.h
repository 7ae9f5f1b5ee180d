#pragma once
// Where everything of the kitchen is (paper 6.1.3) and the primitives that change it: the PR2's
// base moves between areas, either arm picks an item from a place of the area the base is at and
// places it on another, and three non-geometric actions change only the symbolic state: wash (an
// item on the dishwasher; the robot waits for it), cook (a washed cabbage on the microwave; the
// microwave runs on its own) and wait (for a cooking cabbage to be done). The world (ground
// truth), the motion planner's in-the-loop simulation and the knowledge base all use this one
// type, so every item is always accounted for: on one place or in one hand.
//
// possible() holds the task's rules (which place takes which item, washed before cooked before
// served, a glass washed and its plate set before it is placed, nothing taken off a plate or cup);
// what geometry decides (which arm reaches a place, which radish is in front of which cabbage) is
// the layout's (kitchen_layout.h). Time is simulated: every primitive advances the state's clock by
// its duration, nothing sleeps.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tamp::domains::kitchen {

enum class Arm : std::uint8_t { kLeft, kRight };
const char* toString(Arm arm);

/// Where the base can stand: where it starts, and one base pose per piece of furniture.
enum class Area : std::uint8_t { kStart, kWorkingTable, kMealTable, kDishwasher };
inline constexpr int kAreas = 4;
const char* toString(Area area);

enum class ItemKind : std::uint8_t { kCabbage, kRadish, kGlass };
/// Cabbage, radish or glass number `index` (0-based).
struct Item {
  ItemKind kind = ItemKind::kCabbage;
  int index = 0;
  bool operator==(const Item&) const = default;
};
std::string toString(const Item& item);

/// The places items stand on. On the working table: each cabbage's and radish's initial pose,
/// one aside pose per radish, the staging pose (the paper's "predefined position") and the
/// microwave; on the dishwasher two poses; on the meal table each glass's initial pose and, per
/// diner, a plate (the cabbage) and a cup pose next to it (the glass).
enum class PlaceKind : std::uint8_t {
  kCabbageHome,
  kRadishHome,
  kAside,
  kStaging,
  kMicrowave,
  kDishwasher,
  kGlassHome,
  kPlate,
  kCup
};
inline constexpr int kPlaceKinds = 9;
inline constexpr int kDishwasherPoses = 2;
struct Place {
  PlaceKind kind = PlaceKind::kStaging;
  int index = 0;
  bool operator==(const Place&) const = default;
};
std::string toString(const Place& place);
/// The area whose base pose the place is manipulated from.
Area areaOf(PlaceKind kind);

enum class PrimitiveKind : std::uint8_t { kNavigate, kPick, kPlace, kWash, kCook, kWait };
const char* toString(PrimitiveKind kind);
/// Navigate: the base to `area`. Pick: `arm` takes `item` from its place. Place: `arm` puts the
/// item it holds on `place`. Wash / cook / wait: non-geometric, on `item`.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kNavigate;
  Arm arm = Arm::kRight;
  Item item;
  Place place;
  Area area = Area::kStart;
  bool operator==(const Primitive&) const = default;
  /// The agent that performs it: "left_arm", "right_arm", "base", or "robot" (non-geometric).
  const char* agent() const;
};
std::string toString(const Primitive& p);

/// Simulated durations, seconds (this testbed's figures; the paper gives none).
struct KitchenDurations {
  double pick = 3.0, place = 3.0;
  double wash = 30.0;       ///< the dishwasher's cycle, the robot waits by it
  double cook = 60.0;       ///< the microwave's, running while the robot does something else
  double base_speed = 0.5;  ///< m/s over the straight line between two areas' base poses
};

class KitchenState {
 public:
  /// Every item at its initial pose, the base at the start, both hands free, clock 0.
  KitchenState(int diners, int radishes, KitchenDurations durations = {});
  int diners() const { return diners_; }
  int radishes() const { return radishes_; }
  int count(ItemKind kind) const { return kind == ItemKind::kRadish ? radishes_ : diners_; }
  int places(PlaceKind kind) const;

  Area base() const { return base_; }
  std::optional<Item> held(Arm arm) const { return held_[static_cast<int>(arm)]; }
  std::optional<Arm> holder(const Item& item) const;
  /// The place `item` is on; nothing while it is in a hand.
  std::optional<Place> placeOf(const Item& item) const;
  std::optional<Item> occupant(const Place& place) const;
  bool washed(const Item& item) const { return washed_[slot(item)]; }
  bool cooked(int cabbage) const { return cooked_[static_cast<std::size_t>(cabbage)]; }
  bool cooking(int cabbage) const { return cook_end_[static_cast<std::size_t>(cabbage)] >= 0; }
  /// Whether perception has `item` lost: the geometric world's simulator has it elsewhere than
  /// the state (toppled, fallen, knocked off its place or out of its hand). It keeps the place or
  /// hand the state had; nothing is done with it, and the table is not set while it is lost.
  bool lost(const Item& item) const { return lost_[slot(item)]; }
  /// Perception's reading of whether `item` is lost; no primitive, no time.
  void setLost(const Item& item, bool lost);
  /// Simulated seconds since the start.
  double clock() const { return clock_; }
  const KitchenDurations& durations() const { return durations_; }

  /// Whether the task's rules allow `p` now (header comment); geometry is not checked here.
  bool possible(const Primitive& p) const;
  /// Executes `p`, advancing the clock; requires possible(p).
  void apply(const Primitive& p);
  /// Whether `item` may stand on `place` (which place takes which item, what a plate or cup
  /// asks of it); the place may be taken.
  bool accepts(const Place& place, const Item& item) const;
  /// Perception's correction: `item`, on a place of the working table, dishwasher or meal table,
  /// is seen on `place` (free, one that takes it) instead; no primitive, no time. Plates and
  /// cups are final: nothing moves onto or off them so. Throws std::logic_error otherwise.
  void relocate(const Item& item, const Place& place);
  /// The simulated seconds `p` takes from now.
  double duration(const Primitive& p) const;

  /// Every plate holds a cooked cabbage, every cup a washed glass, every radish is at its initial
  /// pose, the hands are free and nothing is lost: the table is set and the working table tidy.
  bool tableSet() const;
  /// What keeps tableSet() false, one line each ("plate2 not set", "radish1 not at its initial
  /// pose", "glass1 in the left hand", "radish2 lost"); empty when the table is set.
  std::vector<std::string> unmetGoal() const;
  /// Every item on exactly one place or in exactly one hand, every place holding at most one
  /// item it accepts, served items cooked / washed: nothing lost, dropped or out of order.
  bool consistent() const;
  /// Served plates and cups.
  int platesSet() const;

 private:
  std::size_t slot(const Item& item) const;
  std::size_t slot(const Place& place) const;

  int diners_, radishes_;
  KitchenDurations durations_;
  Area base_ = Area::kStart;
  std::optional<Item> held_[2];
  std::vector<std::optional<Place>> place_of_;  // by slot(item)
  std::vector<std::optional<Item>> occupant_;   // by slot(place)
  std::vector<std::size_t> place_offset_;       // first slot of each place kind
  std::vector<bool> washed_;                    // by slot(item)
  std::vector<bool> lost_;                      // by slot(item)
  std::vector<bool> cooked_;                    // by cabbage
  std::vector<double> cook_end_;                // by cabbage: when it is done; -1 not cooking
  double clock_ = 0.0;
  int settings_filled_ = 0;  // plates and cups holding an item
  int radishes_home_ = 0;    // radishes at their initial pose
  int lost_count_ = 0;
};

/// The straight-line distance between two areas' base poses, m (travel time: / base_speed).
double areaDistance(Area from, Area to);

/// Calls `f` with every place of `s`, by kind, then index.
template <class F>
void forEachPlace(const KitchenState& s, F&& f) {
  for (int k = 0; k < kPlaceKinds; ++k)
    for (int i = 0; i < s.places(static_cast<PlaceKind>(k)); ++i)
      f(Place{static_cast<PlaceKind>(k), i});
}

}  // namespace tamp::domains::kitchen
