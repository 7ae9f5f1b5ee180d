#include "tamp/domains/hanoi/hanoi_state.h"

#include <cassert>
#include <utility>

namespace tamp::domains::hanoi {

const char* toString(Arm arm) {
  return arm == Arm::kLeft ? "left" : "right";
}

const char* toString(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kPick:
      return "pick";
    case PrimitiveKind::kPlace:
      return "place";
    case PrimitiveKind::kHandOver:
      return "hand_over";
  }
  return "?";
}

const char* toString(Grip grip) {
  return grip == Grip::kPicked ? "picked" : "taken";
}

std::optional<Grip> gripAfter(std::optional<Grip> grip, const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::kPick:
      return Grip::kPicked;
    case PrimitiveKind::kHandOver:
      return Grip::kTaken;
    case PrimitiveKind::kPlace:
      break;
  }
  return grip;
}

std::string toString(const Primitive& p) {
  std::string text = std::string(toString(p.kind)) + "(" + toString(p.arm);
  if (p.kind != PrimitiveKind::kHandOver) text += ", rod " + std::to_string(p.rod + 1);
  return text + ")";
}

HanoiState::HanoiState(int disks, int start) : disks_(disks) {
  assert(disks >= 0 && start >= 0 && start < kRods);
  for (int k = disks - 1; k >= 0; --k) rods_[static_cast<std::size_t>(start)].push_back(k);
}

HanoiState::HanoiState(int disks, std::array<std::vector<int>, kRods> rods, std::optional<int> left,
                       std::optional<int> right)
    : disks_(disks), rods_(std::move(rods)), held_{left, right} {}

std::optional<int> HanoiState::top(int r) const {
  const auto& stack = rod(r);
  if (stack.empty()) return std::nullopt;
  return stack.back();
}

bool HanoiState::legal(Move m) const {
  if (m.from == m.to || m.from < 0 || m.from >= kRods || m.to < 0 || m.to >= kRods) return false;
  const auto disk = top(m.from);
  const auto onto = top(m.to);
  return disk && (!onto || *onto > *disk);
}

bool HanoiState::possible(const Primitive& p) const {
  const auto holding = held(p.arm);
  switch (p.kind) {
    case PrimitiveKind::kPick:
      return handsFree() && p.rod >= 0 && p.rod < kRods && top(p.rod).has_value();
    case PrimitiveKind::kPlace: {
      if (!holding || p.rod < 0 || p.rod >= kRods) return false;
      const auto onto = top(p.rod);
      return !onto || *onto > *holding;
    }
    case PrimitiveKind::kHandOver:
      return holding.has_value() && !held(otherArm(p.arm));
  }
  return false;
}

void HanoiState::apply(const Primitive& p) {
  assert(possible(p));
  auto& hand = held_[static_cast<int>(p.arm)];
  switch (p.kind) {
    case PrimitiveKind::kPick:
      hand = rods_[static_cast<std::size_t>(p.rod)].back();
      rods_[static_cast<std::size_t>(p.rod)].pop_back();
      break;
    case PrimitiveKind::kPlace:
      rods_[static_cast<std::size_t>(p.rod)].push_back(*hand);
      hand.reset();
      break;
    case PrimitiveKind::kHandOver:
      held_[static_cast<int>(otherArm(p.arm))] = hand;
      hand.reset();
      break;
  }
}

bool HanoiState::consistent() const {
  std::vector<int> seen(static_cast<std::size_t>(disks_), 0);
  auto count = [&](int disk) {
    if (disk < 0 || disk >= disks_) return false;
    return ++seen[static_cast<std::size_t>(disk)] == 1;
  };
  for (const auto& stack : rods_)
    for (std::size_t i = 0; i < stack.size(); ++i) {
      if (!count(stack[i])) return false;
      if (i > 0 && stack[i - 1] < stack[i]) return false;  // a larger disk on a smaller one
    }
  for (const auto& hand : held_)
    if (hand && !count(*hand)) return false;
  if (held_[0] && held_[1]) return false;
  for (int s : seen)
    if (s != 1) return false;
  return true;
}

std::string HanoiState::key() const {
  std::string k(static_cast<std::size_t>(disks_), '?');
  for (int r = 0; r < kRods; ++r)
    for (int disk : rod(r)) k[static_cast<std::size_t>(disk)] = static_cast<char>('1' + r);
  for (int a = 0; a < 2; ++a)
    if (held_[a]) k[static_cast<std::size_t>(*held_[a])] = a == 0 ? 'L' : 'R';
  return k;
}

}  // namespace tamp::domains::hanoi
