#include "tamp/domains/kitchen/kitchen_idan_interface.h"

#include <stdexcept>
#include <string>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::kitchen {
namespace {

using Prims = std::vector<Primitive>;

Primitive navigate(Area area) {
  Primitive p;
  p.kind = PrimitiveKind::kNavigate;
  p.area = area;
  return p;
}

Primitive pick(Arm arm, Item item) {
  Primitive p;
  p.kind = PrimitiveKind::kPick;
  p.arm = arm;
  p.item = item;
  return p;
}

Primitive place(Arm arm, Item item, Place at) {
  Primitive p;
  p.kind = PrimitiveKind::kPlace;
  p.arm = arm;
  p.item = item;
  p.place = at;
  return p;
}

Primitive process(PrimitiveKind kind, Item item) {
  Primitive p;
  p.kind = kind;
  p.item = item;
  return p;
}

// Builds an arc's primitives, keeping what its earlier steps change (the base's area, the hands,
// the items moved) beside the KB's state instead of copying it, so that grounding an arc costs the
// same at every size. Each pick takes the best arm on what the earlier steps leave; a navigation
// to where the base already is is dropped. The task's rules are not checked here: the motion
// planner's simulation of the plan checks them (a plan it refuses is no motion). Once the KB has
// learned a primitive infeasible somewhere, the builder also keeps a copy of the state its steps
// reach, to leave out what is known to fail there: the other arm picks, or the arc has no motion.
class PlanBuilder {
 public:
  explicit PlanBuilder(const KitchenKnowledgeBase& kb)
      : kb_(kb),
        base_(kb.state().base()),
        held_{kb.state().held(Arm::kLeft), kb.state().held(Arm::kRight)} {
    if (kb.learnedAny()) scratch_ = kb.state();
  }
  bool go(Area area) {
    if (base_ != area) {
      if (knownToFail(navigate(area))) return false;
      add(navigate(area));
      base_ = area;
    }
    return true;
  }
  /// Picks `item` with the best arm whose pick is not known to fail (navigating to its area
  /// first); nothing to do when a hand holds it already (a place that failed left it there).
  bool take(Item item) {
    if (holds(item)) return true;
    const auto at = placeOf(item);
    if (!at || !go(areaOf(at->kind))) return false;
    std::optional<Item> unavailable[2] = {held_[0], held_[1]};
    std::optional<Arm> arm;
    while ((arm = bestArm(kb_.layout(), *at, unavailable)) && knownToFail(pick(*arm, item)))
      unavailable[static_cast<int>(*arm)] = item;
    if (!arm) return false;
    add(pick(*arm, item));
    held_[static_cast<int>(*arm)] = item;
    moved_.emplace_back(item, std::nullopt);
    return true;
  }
  /// Places `item` from the hand holding it (navigating to the place's area first). A place known
  /// to fail there is re-routed through the other arm (handOver); without one the arc has none.
  bool put(Item item, Place at) {
    std::optional<Arm> arm;
    for (const Arm a : {Arm::kLeft, Arm::kRight})
      if (held_[static_cast<int>(a)] == item) arm = a;
    if (!arm || !go(areaOf(at.kind))) return false;
    if (knownToFail(place(*arm, item, at))) return handOver(*arm, item, at);
    addPlace(*arm, item, at);
    return true;
  }
  bool run(PrimitiveKind kind, Item item) {
    add(process(kind, item));
    return true;
  }
  Prims done() { return std::move(plan_); }
  bool holds(const Item& item) const { return held_[0] == item || held_[1] == item; }

 private:
  bool knownToFail(const Primitive& p) const {
    return scratch_ && kb_.knownInfeasible(*scratch_, p);
  }
  void addPlace(Arm arm, const Item& item, const Place& at) {
    add(place(arm, item, at));
    held_[static_cast<int>(arm)].reset();
    moved_.emplace_back(item, at);
  }
  /// `arm`'s place of `item` on `at` is known to fail: put it down on a free place of the same
  /// area that both arms reach (an aside pose, the staging pose, the dishwasher or back on its
  /// initial pose, whatever takes it), the free other arm picks it there and places it on `at`,
  /// none of the three known to fail. False when no such place is left (or the state the plan
  /// reaches is not followed).
  bool handOver(Arm arm, const Item& item, const Place& at) {
    const Arm other = arm == Arm::kLeft ? Arm::kRight : Arm::kLeft;
    if (!scratch_ || held_[static_cast<int>(other)] || !kb_.layout().reaches(other, at))
      return false;
    for (const PlaceKind kind :
         {PlaceKind::kAside, PlaceKind::kStaging, PlaceKind::kDishwasher, PlaceKind::kCabbageHome,
          PlaceKind::kRadishHome, PlaceKind::kGlassHome}) {
      if (areaOf(kind) != areaOf(at.kind)) continue;
      for (int i = 0; i < scratch_->places(kind); ++i) {
        const Place via{kind, i};
        if (via == at || !kb_.layout().reaches(arm, via) || !kb_.layout().reaches(other, via))
          continue;
        const Primitive steps[3] = {place(arm, item, via), pick(other, item),
                                    place(other, item, at)};
        KitchenState reached = *scratch_;
        bool ok = true;
        for (const Primitive& p : steps) {
          if (!reached.possible(p) || kb_.knownInfeasible(reached, p)) {
            ok = false;
            break;
          }
          reached.apply(p);
        }
        if (!ok) continue;
        addPlace(arm, item, via);
        add(steps[1]);
        held_[static_cast<int>(other)] = item;
        moved_.emplace_back(item, std::nullopt);
        addPlace(other, item, at);
        return true;
      }
    }
    return false;
  }
  void add(const Primitive& p) {
    plan_.push_back(p);
    if (!scratch_) return;
    if (scratch_->possible(p))
      scratch_->apply(p);
    else
      scratch_.reset();  // the simulation refuses the plan anyway
  }
  std::optional<Place> placeOf(const Item& item) const {
    for (auto it = moved_.rbegin(); it != moved_.rend(); ++it)
      if (it->first == item) return it->second;
    return kb_.state().placeOf(item);
  }
  const KitchenKnowledgeBase& kb_;
  Area base_;
  std::optional<Item> held_[2];
  std::vector<std::pair<Item, std::optional<Place>>> moved_;  // in order; the last one counts
  Prims plan_;
  std::optional<KitchenState> scratch_;  // the state plan_ reaches, when the KB learned anything
};

}  // namespace

KitchenIdanInterface::KitchenIdanInterface(KitchenWorld& world, KitchenKnowledgeBase& kb,
                                           KitchenMotionPlanner& planner)
    : world_(world), kb_(kb), planner_(planner) {}

std::optional<std::vector<Primitive>> KitchenIdanInterface::ground(const idan::HyperArc& arc) {
  const std::string& name = arc.name;
  const KitchenState& state = kb_.state();
  // The serving a graph works on: taken up when its first arc is grounded and kept by every graph
  // grown before another_serving_needed ends it (after a failed execution or a radish's move).
  Serving* s = &kb_.beginServing();
  if (s->cabbage >= state.diners() || s->glass >= state.diners() || s->plate >= state.diners())
    return std::nullopt;
  if (name == "go_to_working_table") {
    PlanBuilder b(kb_);
    b.go(Area::kWorkingTable);
    return b.done();
  }
  if (name == "start_serving") return Prims{};
  const Item cabbage{ItemKind::kCabbage, s->cabbage};
  const Item glass{ItemKind::kGlass, s->glass};
  PlanBuilder b(kb_);
  const auto result = [&](bool ok) -> std::optional<Prims> {
    if (!ok) return std::nullopt;
    return b.done();
  };
  // The radish in front of the serving's cabbage, when it stands aside now (moved for it) or is
  // still in a hand (putting it aside or back failed): it is to be put back.
  const auto aside = [&]() -> std::optional<int> {
    const auto radish = kb_.layout().radishInFront(s->cabbage);
    if (!radish) return std::nullopt;
    const Item r{ItemKind::kRadish, *radish};
    if (state.placeOf(r) != Place{PlaceKind::kAside, *radish} && !state.holder(r))
      return std::nullopt;
    return radish;
  };
  // A graph grown after a failed execution, or after a radish moved (the folded graph), may find
  // a step of the serving done already: the cabbage picked, staged or further on, the glass in the
  // dishwasher or washed. Its arc then grounds to nothing to do.
  const auto on = [&](const Item& item, PlaceKind kind) {
    const auto at = state.placeOf(item);
    return at && at->kind == kind;
  };
  const bool cabbage_home = on(cabbage, PlaceKind::kCabbageHome);
  const bool cabbage_held = state.holder(cabbage).has_value();
  const bool cabbage_cooking = state.cooking(s->cabbage) || state.cooked(s->cabbage);
  const Place staging{PlaceKind::kStaging, 0};
  // The radish that obstructs the cabbage now: at its initial pose, the cabbage at its own.
  const auto blocking = [&]() -> std::optional<int> {
    if (!cabbage_home) return std::nullopt;
    return kb_.obstructingRadish(s->cabbage);
  };
  const auto moveRadish = [&](int radish, PlaceKind to) {
    const Item r{ItemKind::kRadish, radish};
    return result(b.take(r) && b.put(r, {to, radish}));
  };
  if (name == "nothing_blocks") return result(!blocking() && !aside());
  if (name == "move_radish_aside") {
    if (const auto radish = blocking()) return moveRadish(*radish, PlaceKind::kAside);
    return result(aside().has_value());
  }
  if (name == "radish_moved") return result(aside().has_value());
  if (name == "move_radish") {
    // The folded graph's one radish sub-sequence: aside while the radish blocks the cabbage (or,
    // still in a hand, has not left for it yet), back once the cabbage has left its initial pose.
    if (const auto radish = blocking()) return moveRadish(*radish, PlaceKind::kAside);
    const auto radish = aside();
    if (!radish) return std::nullopt;
    if (cabbage_home) {
      const Item r{ItemKind::kRadish, *radish};
      return result(state.holder(r) && b.put(r, {PlaceKind::kAside, *radish}));
    }
    return moveRadish(*radish, PlaceKind::kRadishHome);
  }
  if (name == "continue_serving") return Prims{};
  if (name == "pick_cabbage") {
    if (!cabbage_home) return Prims{};
    return result(!blocking() && b.take(cabbage));
  }
  if (name == "stage_cabbage") {
    if (!cabbage_held) return result(!cabbage_home);
    return result(b.put(cabbage, staging));
  }
  if (name == "put_radish_back") {
    const auto radish = aside();
    if (!radish) return std::nullopt;
    return moveRadish(*radish, PlaceKind::kRadishHome);
  }
  if (name == "no_radish_to_restore" || name == "no_radish_aside") return result(!aside());
  if (name == "load_cabbage_in_dishwasher" || name == "load_glass_in_dishwasher") {
    const Item item = name == "load_glass_in_dishwasher" ? glass : cabbage;
    const bool loaded = on(item, PlaceKind::kDishwasher) || state.washed(item);
    if (loaded && !state.holder(item)) return Prims{};
    const auto pose = kb_.freeDishwasherPose();
    return result(pose && b.take(item) && b.put(item, *pose));
  }
  if (name == "wash_cabbage" || name == "clean_glass") {
    const Item item = name == "clean_glass" ? glass : cabbage;
    if (state.washed(item)) return Prims{};
    return result(b.go(Area::kDishwasher) && b.run(PrimitiveKind::kWash, item));
  }
  if (name == "load_cabbage_in_microwave") {
    if (cabbage_cooking || on(cabbage, PlaceKind::kMicrowave)) return Prims{};
    return result(b.take(cabbage) && b.put(cabbage, {PlaceKind::kMicrowave, 0}));
  }
  if (name == "cook_cabbage") {
    if (cabbage_cooking) return Prims{};
    return result(b.go(Area::kWorkingTable) && b.run(PrimitiveKind::kCook, cabbage));
  }
  if (name == "finish_cooking") {
    if (state.cooked(s->cabbage)) return Prims{};
    return result(b.run(PrimitiveKind::kWait, cabbage));
  }
  if (name == "serve_cabbage") {
    if (on(cabbage, PlaceKind::kPlate)) return Prims{};
    return result(b.take(cabbage) && b.put(cabbage, {PlaceKind::kPlate, s->plate}));
  }
  if (name == "serve_glass") {
    if (on(glass, PlaceKind::kCup)) return Prims{};
    return result(b.take(glass) && b.put(glass, {PlaceKind::kCup, s->plate}));
  }
  if (name == "both_servings_ready") return result(kb_.goalReached());
  if (name == "another_serving_needed") {
    if (kb_.goalReached() || state.held(Arm::kLeft) || state.held(Arm::kRight)) return std::nullopt;
    kb_.endServing();
    return b.done();
  }
  throw std::invalid_argument(
      "kitchen domain: hyper-arc '" + name +
      "' is not one the kitchen TMP interface knows (go_to_working_table, nothing_blocks, "
      "move_radish_aside, radish_moved, pick_cabbage, stage_cabbage, put_radish_back, "
      "no_radish_to_restore, load_cabbage_in_dishwasher, wash_cabbage, "
      "load_cabbage_in_microwave, cook_cabbage, load_glass_in_dishwasher, clean_glass, "
      "finish_cooking, serve_cabbage, serve_glass, both_servings_ready, another_serving_needed; "
      "the folded graph's start_serving, move_radish, continue_serving, no_radish_aside)");
}

idan::TransitionResult KitchenIdanInterface::execute(const idan::AugmentedGraph& graph,
                                                     idan::ArcId arc) {
  std::optional<std::vector<Primitive>> plan;
  {
    const ScopedTimer timer(kb_seconds_);
    plan = ground(graph.graph().arc(arc));
  }
  if (!plan) return idan::TransitionResult::noMotion();
  if (plan->empty()) return idan::TransitionResult::executed(kb_.perceive(world_.state()));
  const int candidates = planner_.simulate(*plan, kb_.state());
  if (candidates == 0) {
    // A query that found no motion is a motion failure the KB counts as the PDDL loop's does:
    // NULL, so that a graph with this configuration grounds the arc again (another draw, or
    // another arm once the primitive is known infeasible). What teaches nothing has no motion.
    const auto obstruction = planner_.lastObstruction();
    const ScopedTimer timer(kb_seconds_);
    if (obstruction && kb_.learn(*obstruction)) return idan::TransitionResult::allFailed();
    return idan::TransitionResult::noMotion();
  }
  for (const Primitive& p : *plan)
    if (!world_.execute(p)) {
      kb_.perceive(world_.state());
      return idan::TransitionResult::allFailed();
    }
  return idan::TransitionResult::executed(kb_.perceive(world_.state()));
}

}  // namespace tamp::domains::kitchen
