#include "tamp/geometry/scene/scene.h"

#include <cmath>

namespace tamp::geometry {

bool Region::contains(const Eigen::Vector3d& point, double height_tolerance) const {
  const Eigen::Vector3d local = pose.inverse() * point;
  return std::abs(local.x()) <= 0.5 * size.x() && std::abs(local.y()) <= 0.5 * size.y() &&
         std::abs(local.z()) <= height_tolerance;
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
