#include "tamp/domains/kitchen/kitchen_trace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tamp::domains::kitchen {
namespace {

constexpr double kTableHeight = 0.75;
constexpr double kSlot = 0.22;  // m between two diners' plates (and the meal table's glasses)

// The base pose of each area, and where its furniture stands (x ahead of the start, y left).
constexpr std::array<std::array<double, 2>, kAreas> kBase = {
    {{0.0, 0.0}, {0.45, 0.0}, {0.0, 1.0}, {-0.55, 0.0}}};

TracePose poseAt(double x, double y, double z) {
  return {{x, y, z}, {1.0, 0.0, 0.0, 0.0}};
}

double itemHeight(ItemKind kind) {
  return kind == ItemKind::kGlass ? 0.10 : kind == ItemKind::kCabbage ? 0.08 : 0.05;
}

// Lateral position of the k-th of n side by side, centred.
double slot(int k, int n) {
  return (k - (n - 1) / 2.0) * kSlot;
}

// Where `place` is in the floor plan (x, y).
std::array<double, 2> placeXy(const KitchenLayout& layout, const Place& place) {
  const double lateral = layout.offset(place);
  switch (place.kind) {
    case PlaceKind::kCabbageHome:
      return {1.05, lateral};
    case PlaceKind::kRadishHome:
      return {0.85, lateral};
    case PlaceKind::kAside:
      return {1.25, lateral};
    case PlaceKind::kStaging:
      return {0.85, -0.75};
    case PlaceKind::kMicrowave:
      return {1.05, 0.75};
    case PlaceKind::kDishwasher:
      return {-0.95, place.index == 0 ? 0.1 : -0.1};
    case PlaceKind::kGlassHome:
      return {-slot(place.index, layout.diners()), 1.75};
    case PlaceKind::kPlate:
      return {-slot(place.index, layout.diners()), 1.45};
    case PlaceKind::kCup:
      return {-slot(place.index, layout.diners()) - 0.08, 1.58};
  }
  return {0.0, 0.0};
}

TracePose itemPose(const KitchenLayout& layout, const KitchenState& state, const Item& item) {
  const double half = itemHeight(item.kind) / 2;
  if (const auto place = state.placeOf(item)) {
    const auto [x, y] = placeXy(layout, *place);
    const double top = place->kind == PlaceKind::kMicrowave ? kTableHeight + 0.3 : kTableHeight;
    return poseAt(x, y, top + half);
  }
  const auto base = kBase[static_cast<std::size_t>(state.base())];
  const double side = state.holder(item) == Arm::kLeft ? 0.19 : -0.19;
  return poseAt(base[0] + 0.25, base[1] + side, kTableHeight + 0.2);
}

std::vector<Item> itemsOf(const KitchenLayout& layout) {
  std::vector<Item> items;
  for (const ItemKind kind : {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass}) {
    const int n = kind == ItemKind::kRadish ? layout.radishes() : layout.diners();
    for (int i = 0; i < n; ++i) items.push_back({kind, i});
  }
  return items;
}

std::vector<TraceObjectState> itemsIn(const KitchenLayout& layout, const KitchenState& state) {
  std::vector<TraceObjectState> out;
  for (const Item& item : itemsOf(layout)) {
    const auto place = state.placeOf(item);
    const auto arm = state.holder(item);
    out.push_back({toString(item),
                   place ? toString(*place)
                   : arm ? std::string(toString(*arm)) + "_hand"
                         : std::string("lost"),
                   itemPose(layout, state, item)});
  }
  return out;
}

TraceBody box(std::string name, double x, double y, std::array<double, 3> size, double z) {
  TraceBody b;
  b.name = std::move(name);
  b.shape.size = size;
  b.pose = poseAt(x, y, z);
  b.role = "fixed";
  return b;
}

}  // namespace

TraceScene traceSceneOf(const KitchenLayout& layout) {
  TraceScene scene;
  scene.world = "symbolic";
  double half_row = 0.9;  // the working table spans every lateral offset
  for (const Item& item : itemsOf(layout))
    if (item.kind != ItemKind::kGlass) {
      const Place home{
          item.kind == ItemKind::kCabbage ? PlaceKind::kCabbageHome : PlaceKind::kRadishHome,
          item.index};
      half_row = std::max(half_row, std::abs(layout.offset(home)) + 0.15);
    }
  const double meal_width = std::max(1.0, layout.diners() * kSlot + 0.3);
  scene.fixed = {box("working_table", 1.05, 0.0, {0.75, 2 * half_row, 0.04}, kTableHeight - 0.02),
                 box("microwave", 1.05, 0.75, {0.3, 0.3, 0.3}, kTableHeight + 0.15),
                 box("meal_table", 0.0, 1.6, {meal_width, 0.6, 0.04}, kTableHeight - 0.02),
                 box("dishwasher", -0.95, 0.0, {0.5, 0.6, kTableHeight}, kTableHeight / 2)};
  const KitchenState start = layout.initialState();
  for (const Item& item : itemsOf(layout)) {
    TraceBody body;
    body.name = toString(item);
    const double h = itemHeight(item.kind);
    if (item.kind == ItemKind::kGlass) {
      body.shape.type = "cylinder";
      body.shape.radius = 0.035;
      body.shape.length = h;
    } else {
      body.shape.size = item.kind == ItemKind::kCabbage ? std::array<double, 3>{0.08, 0.08, h}
                                                        : std::array<double, 3>{0.05, 0.05, h};
    }
    body.pose = itemPose(layout, start, item);
    body.role = item.kind == ItemKind::kRadish                                        ? "blocking"
                : item.kind == ItemKind::kCabbage && layout.radishInFront(item.index) ? "target"
                                                                                      : "other";
    scene.objects.push_back(std::move(body));
  }
  scene.arm_bases = {{"left_arm", {kBase[0][0], kBase[0][1] + 0.19}},
                     {"right_arm", {kBase[0][0], kBase[0][1] - 0.19}}};
  return scene;
}

TraceStep traceStepOf(const KitchenLayout& layout, const KitchenState& after, const Primitive& p,
                      bool succeeded) {
  TraceStep step;
  step.kind = toString(p.kind);
  step.agent = p.agent();
  // A place names where the item goes, not the item: it is the one now there (or still held).
  std::optional<Item> item = p.item;
  if (p.kind == PrimitiveKind::kPlace)
    item = succeeded ? after.occupant(p.place) : after.held(p.arm);
  step.object = p.kind == PrimitiveKind::kNavigate ? toString(p.area) : item ? toString(*item) : "";
  step.succeeded = succeeded;
  step.after = itemsIn(layout, after);
  return step;
}

}  // namespace tamp::domains::kitchen
