#include "collision/detail/collision_layout.h"

#include <algorithm>

namespace tamp::geometry::detail {

CollisionLayout::CollisionLayout(const CollisionWorld& world) {
  const RobotModel& robot = *world.robot;
  for (std::size_t l = 0; l < robot.links().size(); ++l)
    for (const LinkCollision& c : robot.links()[l].collisions)
      bodies.push_back({robot.links()[l].name, static_cast<int>(l), c.shape.padded(world.padding),
                        c.origin, robot.isStaticLink(static_cast<int>(l))});
  const std::size_t link_bodies = bodies.size();
  for (const AttachedBody& a : world.attached)
    bodies.push_back({a.name, a.link, a.shape.padded(world.padding), a.link_to_body,
                      robot.isStaticLink(a.link)});

  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (!bodies[b].is_static) moving.push_back(static_cast<int>(b));

  env_allowed.assign(bodies.size(), std::vector<char>(world.obstacles.size(), 0));
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (std::size_t o = 0; o < world.obstacles.size(); ++o)
      env_allowed[b][o] = world.allowed.allowed(bodies[b].name, world.obstacles[o].name) ? 1 : 0;

  auto adjacent = [&](int la, int lb) {
    return robot.geometricParent(la) == lb || robot.geometricParent(lb) == la;
  };
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const RobotBody& a = bodies[i];
      const RobotBody& b = bodies[j];
      if (a.is_static && b.is_static) continue;
      if (world.allowed.allowed(a.name, b.name)) continue;
      if (i < link_bodies && j < link_bodies) {
        if (a.link == b.link || adjacent(a.link, b.link) || robot.collisionDisabled(a.link, b.link))
          continue;
      } else {
        // A held body never checks against its own link or its touch links.
        const auto touches = [&](std::size_t held, int link) {
          const AttachedBody& h = world.attached[held - link_bodies];
          return h.link == link ||
                 std::find(h.touch_links.begin(), h.touch_links.end(), link) != h.touch_links.end();
        };
        if (j >= link_bodies && i < link_bodies && touches(j, a.link)) continue;
      }
      self_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
}

}  // namespace tamp::geometry::detail
