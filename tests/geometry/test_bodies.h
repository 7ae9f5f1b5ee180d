#pragma once
// Bodies the geometry tests build scenes from.
#include <Eigen/Geometry>
#include <string>

#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry::test {

/// An upright cylinder of radius `r` and height `h` centred at `p`.
inline Body cylinderAt(const std::string& name, const Eigen::Vector3d& p, double r, double h) {
  Body b;
  b.name = name;
  b.shape = Shape::cylinder(r, h);
  b.pose.translation() = p;
  return b;
}

}  // namespace tamp::geometry::test
