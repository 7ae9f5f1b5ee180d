#include "tamp/geometry/scene/scene_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tamp/common/text_file.h"
#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw GeometryError(source_ + ": " + path + ": " + what);
  }

  const json& field(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path + "." + key, "missing (required field)");
    return *it;
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, got " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
  }

  double positive(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (v <= 0.0) fail(path, "expected a positive number");
    return v;
  }

  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + std::string(j.type_name()));
    return j.get<std::string>();
  }

  Eigen::VectorXd vector(const json& j, int n, const std::string& path) const {
    if (!j.is_array() || static_cast<int>(j.size()) != n)
      fail(path, "expected an array of " + std::to_string(n) + " numbers");
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = number(j[i], path + "[" + std::to_string(i) + "]");
    return v;
  }

  Eigen::Isometry3d pose(const json& j, const std::string& path) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = vector(field(j, "xyz", path), 3, path + ".xyz");
    if (j.contains("rpy")) {
      const Eigen::VectorXd rpy = vector(j["rpy"], 3, path + ".rpy");
      t.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    }
    return t;
  }

  Shape shape(const json& j, const std::string& path) const {
    const std::string type = string(field(j, "type", path), path + ".type");
    if (type == "box") {
      const Eigen::VectorXd s = vector(field(j, "size", path), 3, path + ".size");
      for (int i = 0; i < 3; ++i) positive(j["size"][i], path + ".size[" + std::to_string(i) + "]");
      return Shape::box(s[0], s[1], s[2]);
    }
    if (type == "sphere")
      return Shape::sphere(positive(field(j, "radius", path), path + ".radius"));
    if (type == "cylinder" || type == "capsule") {
      const double r = positive(field(j, "radius", path), path + ".radius");
      const double l = positive(field(j, "length", path), path + ".length");
      return type == "cylinder" ? Shape::cylinder(r, l) : Shape::capsule(r, l);
    }
    fail(path + ".type", "expected box, cylinder, capsule or sphere, got '" + type + "'");
  }

  Body body(const json& j, const std::string& path) const {
    Body b;
    b.name = string(field(j, "name", path), path + ".name");
    if (b.name.empty()) fail(path + ".name", "expected a non-empty name");
    b.shape = shape(field(j, "shape", path), path + ".shape");
    b.pose = pose(field(j, "pose", path), path + ".pose");
    if (j.contains("kind")) b.kind = string(j["kind"], path + ".kind");
    if (j.contains("colour")) b.colour = string(j["colour"], path + ".colour");
    if (j.contains("target")) {
      if (!j["target"].is_boolean()) fail(path + ".target", "expected true or false");
      b.target = j["target"].get<bool>();
    }
    return b;
  }

  Region region(const json& j, const std::string& path) const {
    Region r;
    r.name = string(field(j, "name", path), path + ".name");
    r.pose = pose(field(j, "pose", path), path + ".pose");
    const Eigen::VectorXd s = vector(field(j, "size", path), 2, path + ".size");
    for (int i = 0; i < 2; ++i) positive(j["size"][i], path + ".size[" + std::to_string(i) + "]");
    r.size = Eigen::Vector2d(s[0], s[1]);
    return r;
  }

 private:
  std::string source_;
};

json poseJson(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation();
  const Eigen::Matrix3d r = t.linear();
  // ZYX Euler angles (URDF rpy convention), stable at pitch = +-pi/2 is not needed here.
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"rpy", {roll, pitch, yaw}}};
}

json shapeJson(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return {{"type", "box"}, {"size", {s.box_size.x(), s.box_size.y(), s.box_size.z()}}};
    case ShapeType::Sphere:
      return {{"type", "sphere"}, {"radius", s.radius}};
    case ShapeType::Cylinder:
    case ShapeType::Capsule:
      return {
          {"type", std::string(shapeTypeName(s.type))}, {"radius", s.radius}, {"length", s.length}};
  }
  return {};
}

json bodyJson(const Body& b) {
  json j = {{"name", b.name}, {"shape", shapeJson(b.shape)}, {"pose", poseJson(b.pose)}};
  if (!b.kind.empty()) j["kind"] = b.kind;
  if (!b.colour.empty()) j["colour"] = b.colour;
  if (b.target) j["target"] = true;
  return j;
}

}  // namespace

SceneFile sceneFileFromJson(const std::string& json_text, const std::string& source) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double (e.g. 1E777).
    throw GeometryError(source + ": invalid JSON (" + e.what() + ")");
  }
  Reader in(source);
  if (!root.is_object()) in.fail("(top level)", "expected an object with fixed, movable, regions");
  Scene scene;
  std::set<std::string> names;
  for (const char* list : {"fixed", "movable"}) {
    if (!root.contains(list)) continue;
    const json& arr = root[list];
    if (!arr.is_array()) in.fail(list, "expected an array of bodies");
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string path = std::string(list) + "[" + std::to_string(i) + "]";
      Body b = in.body(arr[i], path);
      if (!names.insert(b.name).second)
        in.fail(path + ".name", "duplicate body name '" + b.name + "'");
      (std::string(list) == "fixed" ? scene.fixed : scene.movable).push_back(std::move(b));
    }
  }
  if (root.contains("regions")) {
    const json& arr = root["regions"];
    if (!arr.is_array()) in.fail("regions", "expected an array of regions");
    for (std::size_t i = 0; i < arr.size(); ++i)
      scene.regions.push_back(in.region(arr[i], "regions[" + std::to_string(i) + "]"));
  }
  SceneFile file{std::move(scene), std::nullopt};
  if (root.contains("robot")) {
    const json& r = root["robot"];
    SceneRobot robot;
    robot.model = in.string(in.field(r, "model", "robot"), "robot.model");
    if (robot.model.empty()) in.fail("robot.model", "expected a robot name, e.g. baxter");
    robot.base = in.pose(in.field(r, "pose", "robot"), "robot.pose");
    file.robot = std::move(robot);
  }
  return file;
}

Scene sceneFromJson(const std::string& json_text, const std::string& source) {
  return sceneFileFromJson(json_text, source).scene;
}

SceneFile loadSceneFile(const std::string& path) {
  std::string text;
  try {
    text = common::readTextFile(path);
  } catch (const common::FileReadError& e) {
    throw GeometryError(std::string(e.what()) + " (scene file)");
  }
  return sceneFileFromJson(text, path);
}

Scene loadScene(const std::string& path) {
  return loadSceneFile(path).scene;
}

std::string sceneToJson(const Scene& scene) {
  json root = {{"fixed", json::array()}, {"movable", json::array()}, {"regions", json::array()}};
  for (const Body& b : scene.fixed) root["fixed"].push_back(bodyJson(b));
  for (const Body& b : scene.movable) root["movable"].push_back(bodyJson(b));
  for (const Region& r : scene.regions)
    root["regions"].push_back(
        {{"name", r.name}, {"pose", poseJson(r.pose)}, {"size", {r.size.x(), r.size.y()}}});
  return root.dump(2) + "\n";
}

void saveScene(const Scene& scene, const std::string& path) {
  std::ofstream file(path);
  if (!file) throw GeometryError(path + ": cannot write scene file");
  file << sceneToJson(scene);
}

}  // namespace tamp::geometry
