#pragma once
// Scene files (JSON). Format, with every field required unless marked optional:
//   { "fixed":   [ body... ], "movable": [ body... ], "regions": [ region... ],
//     "robot": robot (optional) }
//   body   = { "name": str, "shape": shape, "pose": pose,
//              "kind": str (optional), "colour": str (optional), "target": bool (optional) }
//   shape  = { "type": "box", "size": [x, y, z] } | { "type": "cylinder"|"capsule",
//              "radius": r, "length": l } | { "type": "sphere", "radius": r }
//   pose   = { "xyz": [x, y, z], "rpy": [roll, pitch, yaw] (optional, default 0) }
//   region = { "name": str, "pose": pose, "size": [x, y] }
//   robot  = { "model": str (a robot_library.h name, e.g. "baxter"), "pose": pose (its base in
//              the world) }
// Errors name the file and the field path, e.g. "scene.json: movable[3].shape.radius: expected a
// positive number".

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

/// Which robot stands where in a scene file (the model itself is loaded by robot_library.h).
struct SceneRobot {
  std::string model;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
};

/// A scene file's contents: the scene and, when the file names one, its robot.
struct SceneFile {
  Scene scene;
  std::optional<SceneRobot> robot;
};

/// Parses JSON text; `source` names it in error messages. Throws GeometryError.
Scene sceneFromJson(const std::string& json_text, const std::string& source);
Scene loadScene(const std::string& path);
/// As sceneFromJson / loadScene, with the file's robot.
SceneFile sceneFileFromJson(const std::string& json_text, const std::string& source);
SceneFile loadSceneFile(const std::string& path);
std::string sceneToJson(const Scene& scene);
void saveScene(const Scene& scene, const std::string& path);

}  // namespace tamp::geometry
