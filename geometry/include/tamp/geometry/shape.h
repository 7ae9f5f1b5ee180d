#pragma once

#include <Eigen/Geometry>
#include <string_view>

namespace tamp::geometry {

enum class ShapeType { Box, Cylinder, Sphere, Capsule };

std::string_view shapeTypeName(ShapeType type);

/// A primitive collision shape in its own frame. Cylinders and capsules lie along local z and are
/// centred at the origin; `length` of a capsule is the distance between its sphere centres.
struct Shape {
  ShapeType type = ShapeType::Box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full extents (Box only)
  double radius = 0.0;                                 ///< Cylinder, Sphere, Capsule
  double length = 0.0;                                 ///< Cylinder, Capsule

  static Shape box(double x, double y, double z);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape capsule(double radius, double length);

  /// Radius of the smallest origin-centred sphere containing the shape.
  double boundingRadius() const;
  /// Half height along local z.
  double halfHeight() const;
  /// The shape grown by `padding` on every side (shrunk if negative, never below 1e-4).
  Shape padded(double padding) const;
};

}  // namespace tamp::geometry
