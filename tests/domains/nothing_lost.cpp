#include "nothing_lost.h"

#include "tamp/domains/clutter/geometric_clutter_world.h"

namespace tamp::domains::clutter {

void NothingLostCheck::fail(const std::string& what) {
  if (violation_.empty())
    violation_ = "after execution " + std::to_string(executions_) + " (" + last_ + "): " + what;
}

void NothingLostCheck::operator()(const ClutterWorld& world, const Primitive& p, bool succeeded) {
  ++executions_;
  const ClutterState& state = world.state();
  last_ = std::string(toString(p.kind)) + " " + state.instance().objects[p.object].name + " by " +
          toString(p.arm) + (succeeded ? ", succeeded" : ", failed");
  const std::size_t n = state.instance().objects.size();
  if (before_.empty()) before_.assign(n, Location::kTable);
  const std::vector<Location> now = state.locations();
  if (now.size() != n)
    return fail("locations of " + std::to_string(now.size()) + " objects, not " +
                std::to_string(n));
  std::size_t in_hand[2] = {0, 0};
  for (ObjectId o = 0; o < n; ++o) {
    const std::string name = state.instance().objects[o].name;
    // One place per object: the two views of the state (per object, per gripper) agree.
    if (state.location(o) != now[o]) fail(name + ": location() and locations() disagree");
    for (Arm arm : {Arm::kLeft, Arm::kRight}) {
      const bool held = state.held(arm) == o;
      if (now[o] == handOf(arm)) ++in_hand[static_cast<int>(arm)];
      if (held != (now[o] == handOf(arm)))
        fail(name + ": in the " + toString(arm) + " gripper by one account, not by the other");
    }
    // Storage and the pushed-aside area are final.
    for (Location final : {Location::kStorage, Location::kPushedAside})
      if (before_[o] == final && now[o] != final)
        fail(name + " left " + toString(final) + " for " + toString(now[o]));
  }
  for (int arm = 0; arm < 2; ++arm)
    if (in_hand[arm] > 1) fail(std::to_string(in_hand[arm]) + " objects in one gripper");
  // The primitive's own effect (or, failed in the symbolic world, none at all).
  const Location where = now[p.object];
  if (succeeded) {
    bool as_expected = true;
    switch (p.kind) {
      case PrimitiveKind::kGrasp:
      case PrimitiveKind::kLift:
        as_expected = where == handOf(p.arm);
        break;
      case PrimitiveKind::kPlaceInStorage:
        as_expected = where == Location::kStorage;
        break;
      case PrimitiveKind::kHandOver:
        as_expected = where == handOf(otherArm(p.arm));
        break;
      case PrimitiveKind::kPush:
        as_expected = where == Location::kPushedAside;
        break;
    }
    if (!as_expected)
      fail(std::string(toString(p.kind)) + " of " + state.instance().objects[p.object].name +
           " succeeded but it is " + toString(where));
  } else if (symbolic_ && now != before_) {
    fail(std::string("a failed ") + toString(p.kind) + " changed the state");
  }
  if (!symbolic_) checkGeometric(world);
  before_ = now;
}

void NothingLostCheck::checkGeometric(const ClutterWorld& world) {
  const auto* geometric = dynamic_cast<const GeometricClutterWorld*>(&world);
  if (geometric == nullptr) return fail("not the geometric world");
  for (const std::string& name : geometric->fallen()) fail(name + " fell (the simulator)");
  const ClutterState& state = world.state();
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const auto sim_held = geometric->simulator().held(toString(arm));
    const auto held = state.held(arm);
    const std::string state_name = held ? state.instance().objects[*held].name : "nothing";
    if (sim_held.value_or("nothing") != state_name)
      fail(std::string("the ") + toString(arm) + " gripper holds " + sim_held.value_or("nothing") +
           " in the simulator, " + state_name + " in the state");
  }
}

}  // namespace tamp::domains::clutter
