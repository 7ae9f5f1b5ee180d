#pragma once
// Seeded generator of table-top clutter: N cylinders and boxes standing on a table, no two
// overlapping (with a clearance), every one within reach of at least one of the given reach
// spheres (e.g. the arms' shoulders). The same options and seed give the same scene.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

struct ReachSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.8;
};

struct TableSceneOptions {
  int object_count = 20;
  std::uint64_t seed = 1;
  Eigen::Vector3d table_centre{0.55, 0.0, -0.02};  ///< box centre; top at centre.z + size.z / 2
  Eigen::Vector3d table_size{0.7, 1.2, 0.04};
  /// Where objects stand: a rectangle (x, y sizes) centred on the table, or the whole table when
  /// zero. A smaller area leaves free table around the clutter (room to push or set objects
  /// down).
  Eigen::Vector2d area_size = Eigen::Vector2d::Zero();
  double border = 0.03;        ///< keep objects this far from the table edge
  double clearance = 0.02;     ///< minimum gap between objects' footprints
  double box_fraction = 0.25;  ///< share of boxes among the objects (the rest are cylinders)
  double min_radius = 0.02, max_radius = 0.035;  ///< cylinder radius / box half width
  double min_height = 0.08, max_height = 0.16;
  std::vector<ReachSphere> reach;  ///< empty: no reach constraint
  double min_reach_distance =
      0.25;  ///< objects closer than this to every sphere centre are refused
  int max_tries_per_object = 2000;
};

/// Throws GeometryError when the objects do not fit (too many for the table and clearance).
Scene generateTableScene(const TableSceneOptions& options);

/// Radius of the object's footprint circle (a box's half diagonal in xy).
double footprintRadius(const Body& body);

}  // namespace tamp::geometry
