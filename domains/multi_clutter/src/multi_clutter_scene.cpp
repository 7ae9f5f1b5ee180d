#include "tamp/domains/multi_clutter/multi_clutter_scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "tamp/domains/multi_clutter/obstacle_identification.h"

namespace tamp::domains::multi_clutter {
namespace {

// mt19937_64 is fully specified by the standard, the distributions are not: mapped by hand so
// that scenes are identical across standard libraries.
double uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

// Cylinders already placed, bucketed by cell, so that a placement costs a few comparisons
// however large the table.
class PlacementGrid {
 public:
  explicit PlacementGrid(double cell) : cell_(cell) {}
  bool fits(const std::vector<SceneObject>& placed, Point c, double radius, double gap) const {
    const auto [cx, cy] = cellOf(c);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (std::size_t i : it->second) {
          const SceneObject& o = placed[i];
          if (std::hypot(o.center.x - c.x, o.center.y - c.y) < o.radius + radius + gap)
            return false;
        }
      }
    return true;
  }
  void add(std::size_t index, Point c) {
    const auto [cx, cy] = cellOf(c);
    cells_[key(cx, cy)].push_back(index);
  }

 private:
  std::pair<long, long> cellOf(Point c) const {
    return {static_cast<long>(std::floor(c.x / cell_)), static_cast<long>(std::floor(c.y / cell_))};
  }
  static std::uint64_t key(long x, long y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
           static_cast<std::uint32_t>(y);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

MultiClutterScene generateMultiClutterScene(const MultiClutterSceneOptions& o) {
  if (o.targets == 0 || o.targets > o.objects)
    throw std::invalid_argument("multi_clutter: " + std::to_string(o.targets) + " targets among " +
                                std::to_string(o.objects) +
                                " objects; expected 1 to the number of objects");
  std::mt19937_64 g(o.seed);
  MultiClutterScene s;
  s.seed = o.seed;
  s.grasp = o.grasp;
  s.table_side =
      std::max(o.min_table_side, std::sqrt(static_cast<double>(o.objects) * o.area_per_object));
  s.robots = {{"robot1", {s.table_side / 2, -o.base_offset}},
              {"robot2", {s.table_side / 2, s.table_side + o.base_offset}}};
  PlacementGrid grid(2 * o.max_radius + o.gap);
  constexpr int kTriesPerObject = 10'000;
  for (std::size_t i = 0; i < o.objects; ++i) {
    const double radius = o.min_radius + (o.max_radius - o.min_radius) * uniform(g);
    bool placed = false;
    for (int k = 0; k < kTriesPerObject && !placed; ++k) {
      const Point c{radius + (s.table_side - 2 * radius) * uniform(g),
                    radius + (s.table_side - 2 * radius) * uniform(g)};
      if (!grid.fits(s.objects, c, radius, o.gap)) continue;
      grid.add(s.objects.size(), c);
      s.objects.push_back({"o" + std::to_string(i + 1), c, radius, false});
      placed = true;
    }
    if (!placed)
      throw std::invalid_argument("multi_clutter: could not place object " + std::to_string(i + 1) +
                                  " without overlap; expected a larger "
                                  "area per object than " +
                                  std::to_string(o.area_per_object));
  }
  std::vector<ObjectId> graspable;
  for (ObjectId i = 0; i < s.objects.size(); ++i)
    for (RobotId r = 0; r < s.robots.size(); ++r)
      if (!feasibleGraspAngles(s, r, i).empty()) {
        graspable.push_back(i);
        break;
      }
  if (graspable.size() < o.targets)
    throw std::invalid_argument("multi_clutter: only " + std::to_string(graspable.size()) +
                                " objects are graspable by a robot; expected at least " +
                                std::to_string(o.targets) + " for the targets");
  for (std::size_t k = 0; k < o.targets; ++k) {
    const std::size_t pick =
        k + static_cast<std::size_t>(uniform(g) * static_cast<double>(graspable.size() - k));
    std::swap(graspable[k], graspable[std::min(pick, graspable.size() - 1)]);
    s.targets.push_back(graspable[k]);
  }
  std::sort(s.targets.begin(), s.targets.end());
  for (ObjectId t : s.targets) s.objects[t].target = true;
  return s;
}

}  // namespace tamp::domains::multi_clutter
