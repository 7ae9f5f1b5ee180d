#include "tamp/geometry/scene/scene.h"

#include <cmath>

namespace tamp::geometry {

bool Region::contains(const Eigen::Vector3d& point, double height_tolerance) const {
  const Eigen::Vector3d local = pose.inverse() * point;
  return std::abs(local.x()) <= 0.5 * size.x() && std::abs(local.y()) <= 0.5 * size.y() &&
         std::abs(local.z()) <= height_tolerance;
}

bool Region::containsFootprint(const Eigen::Vector2d& xy, double radius, double margin) const {
  const Eigen::Vector3d local = pose.inverse() * Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  return std::abs(local.x()) <= 0.5 * size.x() - radius - margin &&
         std::abs(local.y()) <= 0.5 * size.y() - radius - margin;
}

const Body* Scene::findBody(const std::string& name) const {
  for (const Body& b : fixed)
    if (b.name == name) return &b;
  for (const Body& b : movable)
    if (b.name == name) return &b;
  return nullptr;
}

Body* Scene::findMovable(const std::string& name) {
  for (Body& b : movable)
    if (b.name == name) return &b;
  return nullptr;
}

const Region* Scene::findRegion(const std::string& name) const {
  for (const Region& r : regions)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace tamp::geometry
