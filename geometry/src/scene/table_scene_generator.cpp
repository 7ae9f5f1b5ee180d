#include "tamp/geometry/scene/table_scene_generator.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  // Own mapping so that a seed gives the same scene with every standard library.
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + u * (hi - lo);
}

}  // namespace

double footprintRadius(const Body& body) {
  const Shape& s = body.shape;
  if (s.type == ShapeType::Box) return 0.5 * std::hypot(s.box_size.x(), s.box_size.y());
  return s.radius;
}

Scene generateTableScene(const TableSceneOptions& o) {
  std::mt19937_64 rng(o.seed);
  Scene scene;
  Body table;
  table.name = "table";
  table.kind = "table";
  table.shape = Shape::box(o.table_size.x(), o.table_size.y(), o.table_size.z());
  table.pose.translation() = o.table_centre;
  scene.fixed.push_back(table);
  const double top = o.table_centre.z() + 0.5 * o.table_size.z();
  Region region;
  region.name = "table_top";
  region.pose.translation() = Eigen::Vector3d(o.table_centre.x(), o.table_centre.y(), top);
  region.size = o.table_size.head<2>();
  scene.regions.push_back(region);

  const double area_x = o.area_size.x(), area_y = o.area_size.y();
  static const char* kColours[] = {"red", "green", "blue", "yellow"};
  for (int i = 0; i < o.object_count; ++i) {
    Body b;
    const bool is_box = uniform(rng, 0.0, 1.0) < o.box_fraction;
    const double r = uniform(rng, o.min_radius, o.max_radius);
    const double h = uniform(rng, o.min_height, o.max_height);
    b.name = (is_box ? "box_" : "cylinder_") + std::to_string(i);
    b.kind = is_box ? "box" : "cylinder";
    b.colour = kColours[i % 4];
    b.shape = is_box ? Shape::box(2 * r, 2 * r, h) : Shape::cylinder(r, h);
    const double fr = footprintRadius(b);
    bool placed = false;
    for (int t = 0; t < o.max_tries_per_object && !placed; ++t) {
      const double hx =
          std::min(0.5 * o.table_size.x() - o.border, area_x > 0 ? 0.5 * area_x : 1e300) - fr;
      const double hy =
          std::min(0.5 * o.table_size.y() - o.border, area_y > 0 ? 0.5 * area_y : 1e300) - fr;
      if (hx <= 0 || hy <= 0) break;
      const Eigen::Vector3d p(o.table_centre.x() + uniform(rng, -hx, hx),
                              o.table_centre.y() + uniform(rng, -hy, hy), top + 0.5 * h);
      const double yaw = is_box ? uniform(rng, -M_PI, M_PI) : 0.0;
      bool ok = o.reach.empty();
      for (const ReachSphere& s : o.reach) {
        const double d = (p - s.centre).norm();
        if (d <= s.radius && d >= o.min_reach_distance) ok = true;
      }
      for (const Body& other : scene.movable) {
        if (!ok) break;
        const double d = (p - other.pose.translation()).head<2>().norm();
        ok = d >= fr + footprintRadius(other) + o.clearance;
      }
      if (!ok) continue;
      b.pose = Eigen::Isometry3d::Identity();
      b.pose.translation() = p;
      b.pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      placed = true;
    }
    if (!placed)
      throw GeometryError("generateTableScene: could not place object " + std::to_string(i) +
                          " of " + std::to_string(o.object_count) +
                          " without overlap within reach (expected fewer objects, a larger table "
                          "or a smaller clearance)");
    scene.movable.push_back(b);
  }
  return scene;
}

}  // namespace tamp::geometry
