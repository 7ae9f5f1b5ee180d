#pragma once
// Scene: what is in the workspace. Fixed bodies (table, storage, rods, dishwasher, walls), movable
// objects (cylinders, boxes) with semantic tags, and regions (table top, storage, placement slots).
// Poses are in the world frame; a body's shape is centred on its pose (cylinders along local z).
// Plain data: copy it freely. JSON I/O is in scene_json.h, generators in table_scene_generator.h.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "tamp/geometry/shape.h"

namespace tamp::geometry {

struct Body {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string kind;    ///< e.g. table, rod, disk, cabbage, radish, glass
  std::string colour;  ///< free text, e.g. red
  bool target = false;
};

/// A horizontal rectangle on a surface: objects placed in it stand on `pose`'s xy plane.
struct Region {
  std::string name;
  Eigen::Isometry3d pose =
      Eigen::Isometry3d::Identity();               ///< centre of the rectangle on the surface
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  ///< extents along the pose's x and y
  /// True when the point's projection lies inside the rectangle (and within `height_tolerance`).
  bool contains(const Eigen::Vector3d& point, double height_tolerance = 1e9) const;
  /// True when a disc of `radius` about `xy` (a footprint in the surface's plane) lies inside the
  /// rectangle with `margin` to spare on every side.
  bool containsFootprint(const Eigen::Vector2d& xy, double radius, double margin = 0.0) const;
};

struct Scene {
  std::vector<Body> fixed;
  std::vector<Body> movable;
  std::vector<Region> regions;

  /// Lookups by name over fixed and movable bodies; nullptr when missing.
  const Body* findBody(const std::string& name) const;
  Body* findMovable(const std::string& name);
  const Region* findRegion(const std::string& name) const;
};

}  // namespace tamp::geometry
