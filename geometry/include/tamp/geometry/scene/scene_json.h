#pragma once
// Scene files (JSON). Format, with every field required unless marked optional:
//   { "fixed":   [ body... ], "movable": [ body... ], "regions": [ region... ] }
//   body   = { "name": str, "shape": shape, "pose": pose,
//              "kind": str (optional), "colour": str (optional), "target": bool (optional) }
//   shape  = { "type": "box", "size": [x, y, z] } | { "type": "cylinder"|"capsule",
//              "radius": r, "length": l } | { "type": "sphere", "radius": r }
//   pose   = { "xyz": [x, y, z], "rpy": [roll, pitch, yaw] (optional, default 0) }
//   region = { "name": str, "pose": pose, "size": [x, y] }
// Errors name the file and the field path, e.g. "scene.json: movable[3].shape.radius: expected a
// positive number".

#include <string>

#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

/// Parses JSON text; `source` names it in error messages. Throws GeometryError.
Scene sceneFromJson(const std::string& json_text, const std::string& source);
Scene loadScene(const std::string& path);
std::string sceneToJson(const Scene& scene);
void saveScene(const Scene& scene, const std::string& path);

}  // namespace tamp::geometry
