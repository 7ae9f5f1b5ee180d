#include "tamp/domains/clutter/clutter_instance.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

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

}  // namespace

void computeBlockers(ClutterInstance& instance, double gripper_clearance) {
  const std::size_t n = instance.objects.size();
  instance.blockers.assign(n, {});
  for (ObjectId o = 0; o < n; ++o) {
    const ClutterObject& obj = instance.objects[o];
    // The corridor runs from the near edge, in front of the arm's side, straight to the object.
    const double ax = obj.x, ay = 0.0;
    std::vector<std::pair<double, ObjectId>> found;
    for (ObjectId b = 0; b < n; ++b) {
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

  for (std::size_t k = 0; k < options.objects; ++k) {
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
      }
      obj.x = (unit(rng) - 0.5) * (instance.table_width - 2 * obj.radius);
      obj.y = obj.radius + unit(rng) * (instance.table_depth - 2 * obj.radius);
      const bool free = std::none_of(
          instance.objects.begin(), instance.objects.end(), [&](const ClutterObject& other) {
            return std::hypot(other.x - obj.x, other.y - obj.y) < other.radius + obj.radius + 0.01;
          });
      if (free) break;
    }
    obj.name = std::string(obj.large ? "box" : (obj.box ? "box" : "cyl")) + std::to_string(k);
    instance.objects.push_back(obj);
  }
  for (ClutterObject& obj : instance.objects) {
    const double dl = std::hypot(obj.x - armX(instance, Arm::kLeft), obj.y);
    const double dr = std::hypot(obj.x - armX(instance, Arm::kRight), obj.y);
    obj.closest_arm = dl <= dr ? Arm::kLeft : Arm::kRight;
    obj.distance_to_arm = std::min(dl, dr);
  }
  computeBlockers(instance, options.gripper_clearance);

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
