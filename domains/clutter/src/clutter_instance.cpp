#include "tamp/domains/clutter/clutter_instance.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace tamp::domains::clutter {

const char* toString(Arm arm) {
  return arm == Arm::kLeft ? "left_arm" : "right_arm";
}

namespace {

// Arm bases sit at the near edge (y = 0), a quarter of the table in from each side.
double armX(const ClutterInstance& instance, Arm arm) {
  return (arm == Arm::kLeft ? -0.25 : 0.25) * instance.table_width;
}

// Distance from point (px, py) to the segment (ax, ay)-(bx, by).
double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

// The objects placed so far in square cells wider than any two objects plus their gap, so a free
// spot is checked against the 3 x 3 cells around it instead of every object (generation stays
// near-linear in the number of objects; the test itself is unchanged). The cells are one dense
// array over the table with a linked list per cell through the objects: a few allocations, so a
// generation stopped by its deadline does not spend long freeing a million small vectors.
class PlacementGrid {
 public:
  static constexpr double kGap = 0.01;
  static constexpr double kMaxRadius = 0.08;  // the largest radius generateClutterInstance draws
  static constexpr double kCell = 2 * kMaxRadius + kGap;

  /// Covers a table `width` wide (centred on x = 0) and `depth` deep (from y = 0); the objects
  /// already placed are filed again.
  void cover(double width, double depth, const std::vector<ClutterObject>& objects) {
    x0_ = -width / 2 - kCell;
    columns_ = static_cast<std::int64_t>(std::ceil((width + 2 * kCell) / kCell)) + 1;
    rows_ = static_cast<std::int64_t>(std::ceil((depth + 2 * kCell) / kCell)) + 1;
    head_.assign(static_cast<std::size_t>(columns_ * rows_), kNone);
    next_.clear();
    for (ObjectId o = 0; o < objects.size(); ++o) add(objects[o].x, objects[o].y, o);
  }

  bool isFree(double x, double y, double radius, const std::vector<ClutterObject>& objects) const {
    const auto [cx, cy] = cellOf(x, y);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t c = cx + dx, r = cy + dy;
        if (c < 0 || r < 0 || c >= columns_ || r >= rows_) continue;
        for (ObjectId o = head_[static_cast<std::size_t>(r * columns_ + c)]; o != kNone;
             o = next_[o]) {
          const ClutterObject& other = objects[o];
          if (std::hypot(other.x - x, other.y - y) < other.radius + radius + kGap) return false;
        }
      }
    return true;
  }
  /// Files object `o` (the next id: objects are added in order) at (x, y).
  void add(double x, double y, ObjectId o) {
    const auto [cx, cy] = cellOf(x, y);
    assert(o == next_.size() && cx >= 0 && cy >= 0 && cx < columns_ && cy < rows_);
    ObjectId& head = head_[static_cast<std::size_t>(cy * columns_ + cx)];
    next_.push_back(head);
    head = o;
  }

 private:
  static constexpr ObjectId kNone = std::numeric_limits<ObjectId>::max();
  std::pair<std::int64_t, std::int64_t> cellOf(double x, double y) const {
    return {static_cast<std::int64_t>(std::floor((x - x0_) / kCell)),
            static_cast<std::int64_t>(std::floor((y + kCell) / kCell))};
  }
  double x0_ = 0.0;
  std::int64_t columns_ = 0, rows_ = 0;
  std::vector<ObjectId> head_;  ///< per cell: the last object filed there, or kNone
  std::vector<ObjectId> next_;  ///< per object: the one filed before it in its cell
};

}  // namespace

void computeBlockers(ClutterInstance& instance, double gripper_clearance,
                     const Deadline& deadline) {
  const std::size_t n = instance.objects.size();
  instance.blockers.assign(n, {});
  // A corridor runs straight from the near edge to its object, so whatever stands in it is at
  // most the widest corridor's half width away in x: only that band of the objects sorted by x
  // is tested, which keeps large tables near-linear.
  double max_radius = 0.0;
  for (const ClutterObject& obj : instance.objects) max_radius = std::max(max_radius, obj.radius);
  std::vector<ObjectId> by_x(n);
  for (ObjectId o = 0; o < n; ++o) by_x[o] = o;
  std::sort(by_x.begin(), by_x.end(),
            [&](ObjectId a, ObjectId b) { return instance.objects[a].x < instance.objects[b].x; });
  auto xOf = [&](ObjectId o) { return instance.objects[o].x; };
  for (ObjectId o = 0; o < n; ++o) {
    if ((o & 1023) == 0 && deadline.expired())
      throw DeadlinePassed("the deadline passed while finding the blockers of the generated table");
    const ClutterObject& obj = instance.objects[o];
    const double ax = obj.x, ay = 0.0;
    const double band = obj.radius + gripper_clearance / 2 + max_radius;
    auto first = std::lower_bound(by_x.begin(), by_x.end(), obj.x - band,
                                  [&](ObjectId b, double x) { return xOf(b) < x; });
    std::vector<std::pair<double, ObjectId>> found;
    for (auto it = first; it != by_x.end() && xOf(*it) <= obj.x + band; ++it) {
      const ObjectId b = *it;
      if (b == o) continue;
      const ClutterObject& other = instance.objects[b];
      if (other.y >= obj.y) continue;  // only objects nearer the robot stand in the way
      const double half_width = obj.radius + gripper_clearance / 2 + other.radius;
      if (segmentDistance(other.x, other.y, ax, ay, obj.x, obj.y) < half_width)
        found.push_back({obj.y - other.y, b});
    }
    std::sort(found.begin(), found.end());
    for (const auto& [distance, b] : found) instance.blockers[o].push_back(b);
  }
}

ClutterInstance generateClutterInstance(const ClutterInstanceOptions& options) {
  if (options.objects == 0) throw std::invalid_argument("a clutter instance needs objects");
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ClutterInstance instance;
  instance.seed = options.seed;
  const double area = std::max(options.min_table_area, options.area_per_object * options.objects);
  instance.table_depth = std::sqrt(area / 2.0);  // twice as wide as deep
  instance.table_width = 2.0 * instance.table_depth;

  PlacementGrid placed;
  placed.cover(instance.table_width, instance.table_depth, instance.objects);
  for (std::size_t k = 0; k < options.objects; ++k) {
    if ((k & 1023) == 0 && options.deadline.expired())
      throw DeadlinePassed("the deadline passed while placing the generated table's objects");
    ClutterObject obj;
    obj.large = unit(rng) < options.large_fraction;
    obj.box = obj.large || unit(rng) < 0.3;
    obj.radius = obj.large ? 0.06 + 0.02 * unit(rng) : 0.025 + 0.015 * unit(rng);
    // Rejection sampling for a free spot; when the table is close to saturated, it grows by 5%
    // (objects already placed stay where they are), so every size can be generated.
    for (int attempt = 1;; ++attempt) {
      if (attempt % 2000 == 0) {
        instance.table_width *= 1.05;
        instance.table_depth *= 1.05;
        placed.cover(instance.table_width, instance.table_depth, instance.objects);
      }
      obj.x = (unit(rng) - 0.5) * (instance.table_width - 2 * obj.radius);
      obj.y = obj.radius + unit(rng) * (instance.table_depth - 2 * obj.radius);
      if (placed.isFree(obj.x, obj.y, obj.radius, instance.objects)) break;
    }
    obj.name = std::string(obj.large ? "box" : (obj.box ? "box" : "cyl")) + std::to_string(k);
    placed.add(obj.x, obj.y, static_cast<ObjectId>(instance.objects.size()));
    instance.objects.push_back(obj);
  }
  for (ClutterObject& obj : instance.objects) {
    const double dl = std::hypot(obj.x - armX(instance, Arm::kLeft), obj.y);
    const double dr = std::hypot(obj.x - armX(instance, Arm::kRight), obj.y);
    obj.closest_arm = dl <= dr ? Arm::kLeft : Arm::kRight;
    obj.distance_to_arm = std::min(dl, dr);
  }
  computeBlockers(instance, options.gripper_clearance, options.deadline);

  // The target is a graspable object drawn at random, preferring the far half (more clutter).
  std::vector<ObjectId> candidates;
  for (ObjectId o = 0; o < instance.objects.size(); ++o)
    if (!instance.objects[o].large && instance.objects[o].y > instance.table_depth / 2)
      candidates.push_back(o);
  if (candidates.empty())
    for (ObjectId o = 0; o < instance.objects.size(); ++o)
      if (!instance.objects[o].large) candidates.push_back(o);
  if (candidates.empty()) {
    instance.objects[0].large = false;  // every object drawn large: make one graspable
    candidates.push_back(0);
  }
  instance.target = candidates[rng() % candidates.size()];
  instance.objects[instance.target].name = "target";
  return instance;
}

std::vector<ObjectId> blockingSet(const ClutterInstance& instance, ObjectId object,
                                  const std::function<bool(ObjectId)>& present) {
  // Depth-first post-order: an object is listed after everything that blocks it. The marks of
  // what the search reached are stamped with a fresh epoch in an array kept between calls, so a
  // call costs what it reaches, not the size of the table (the knowledge base asks at every step).
  thread_local std::vector<std::uint64_t> marks;
  thread_local std::uint64_t epoch = 0;
  if (marks.size() < instance.objects.size()) marks.resize(instance.objects.size(), 0);
  ++epoch;
  auto firstVisit = [&](ObjectId o) { return marks[o] != epoch && (marks[o] = epoch, true); };
  std::vector<ObjectId> order;
  firstVisit(object);
  std::vector<std::pair<ObjectId, std::size_t>> stack{{object, 0}};
  while (!stack.empty()) {
    auto& [o, next] = stack.back();
    if (next < instance.blockers[o].size()) {
      const ObjectId b = instance.blockers[o][next++];
      if ((!present || present(b)) && firstVisit(b)) {
        stack.push_back({b, 0});
      }
      continue;
    }
    if (o != object) order.push_back(o);
    stack.pop_back();
  }
  return order;
}

}  // namespace tamp::domains::clutter
