#include "tamp/geometry/shape.h"

#include <algorithm>
#include <cmath>

namespace tamp::geometry {

std::string_view shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::Box:
      return "box";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Capsule:
      return "capsule";
  }
  return "?";
}

Shape Shape::box(double x, double y, double z) {
  Shape s;
  s.type = ShapeType::Box;
  s.box_size = {x, y, z};
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = ShapeType::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = ShapeType::Sphere;
  s.radius = radius;
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = ShapeType::Capsule;
  s.radius = radius;
  s.length = length;
  return s;
}

double Shape::boundingRadius() const {
  switch (type) {
    case ShapeType::Box:
      return 0.5 * box_size.norm();
    case ShapeType::Cylinder:
      return std::hypot(radius, 0.5 * length);
    case ShapeType::Sphere:
      return radius;
    case ShapeType::Capsule:
      return radius + 0.5 * length;
  }
  return 0.0;
}

double Shape::halfHeight() const {
  switch (type) {
    case ShapeType::Box:
      return 0.5 * box_size.z();
    case ShapeType::Cylinder:
      return 0.5 * length;
    case ShapeType::Sphere:
      return radius;
    case ShapeType::Capsule:
      return radius + 0.5 * length;
  }
  return 0.0;
}

Shape Shape::padded(double padding) const {
  constexpr double kMin = 1e-4;
  Shape s = *this;
  switch (type) {
    case ShapeType::Box:
      for (int i = 0; i < 3; ++i) s.box_size[i] = std::max(kMin, box_size[i] + 2.0 * padding);
      break;
    case ShapeType::Cylinder:
      s.radius = std::max(kMin, radius + padding);
      s.length = std::max(kMin, length + 2.0 * padding);
      break;
    case ShapeType::Sphere:
    case ShapeType::Capsule:
      s.radius = std::max(kMin, radius + padding);
      break;
  }
  return s;
}

}  // namespace tamp::geometry
