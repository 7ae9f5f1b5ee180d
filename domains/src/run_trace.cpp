#include "tamp/domains/run_trace.h"

#include <nlohmann/json.hpp>

namespace tamp::domains {
namespace {

using nlohmann::json;

json toJson(const TracePose& p) {
  return {{"xyz", p.xyz}, {"quat", p.quat}};
}

json toJson(const TraceShape& s) {
  if (s.type == "box") return {{"type", s.type}, {"size", s.size}};
  if (s.type == "sphere") return {{"type", s.type}, {"radius", s.radius}};
  return {{"type", s.type}, {"radius", s.radius}, {"length", s.length}};
}

json toJson(const TraceBody& b) {
  return {{"name", b.name}, {"shape", toJson(b.shape)}, {"pose", toJson(b.pose)}, {"role", b.role}};
}

json toJson(const TraceStep& s) {
  json path = json::array();
  for (const TraceWaypoint& w : s.path) {
    json held = json::array();
    for (const TraceHeld& h : w.held)
      held.push_back({{"name", h.name}, {"agent", h.agent}, {"pose", toJson(h.pose)}});
    json moved = json::array();
    for (const TraceMoved& m : w.moved)
      moved.push_back({{"name", m.name}, {"pose", toJson(m.pose)}});
    path.push_back({{"q", w.q}, {"held", held}, {"moved", moved}});
  }
  json after = json::array();
  for (const TraceObjectState& o : s.after)
    after.push_back({{"name", o.name}, {"location", o.location}, {"pose", toJson(o.pose)}});
  return {{"kind", s.kind},   {"agent", s.agent}, {"object", s.object}, {"succeeded", s.succeeded},
          {"depth", s.depth}, {"path", path},     {"after", after}};
}

json toJson(const TraceEvent& e) {
  json j = {{"type", e.type}, {"before_step", e.before_step}, {"graph", e.graph}};
  if (e.configuration >= 0) j["configuration"] = e.configuration;
  if (!e.arc.empty()) j["arc"] = e.arc;
  if (!e.result.empty()) j["result"] = e.result;
  if (!e.actions.empty()) j["actions"] = e.actions;
  if (!e.grounded.empty()) j["grounded"] = e.grounded;
  if (!e.note.empty()) j["note"] = e.note;
  return j;
}

TracePose poseOf(const json& j) {
  TracePose p;
  p.xyz = j.at("xyz").get<std::array<double, 3>>();
  p.quat = j.at("quat").get<std::array<double, 4>>();
  return p;
}

TraceShape shapeOf(const json& j) {
  TraceShape s;
  s.type = j.at("type").get<std::string>();
  if (s.type == "box") {
    s.size = j.at("size").get<std::array<double, 3>>();
  } else if (s.type == "sphere") {
    s.radius = j.at("radius").get<double>();
  } else if (s.type == "cylinder" || s.type == "capsule") {
    s.radius = j.at("radius").get<double>();
    s.length = j.at("length").get<double>();
  } else {
    throw TraceError("shape type '" + s.type + "': expected box, cylinder, capsule or sphere");
  }
  return s;
}

TraceBody bodyOf(const json& j) {
  return {j.at("name").get<std::string>(), shapeOf(j.at("shape")), poseOf(j.at("pose")),
          j.value("role", std::string("other"))};
}

}  // namespace

std::string runTraceToJson(const RunTrace& t) {
  json scene = {{"world", t.scene.world}};
  json robots = json::array();
  for (const TraceRobot& r : t.scene.robots)
    robots.push_back({{"name", r.name},
                      {"base", toJson(r.base)},
                      {"variables", r.variables},
                      {"start", r.start},
                      {"agents", r.agents}});
  scene["robots"] = robots;
  for (const char* key : {"fixed", "objects"}) {
    json bodies = json::array();
    for (const TraceBody& b : key[0] == 'f' ? t.scene.fixed : t.scene.objects)
      bodies.push_back(toJson(b));
    scene[key] = bodies;
  }
  json regions = json::array();
  for (const TraceRegion& r : t.scene.regions)
    regions.push_back({{"name", r.name}, {"pose", toJson(r.pose)}, {"size", r.size}});
  scene["regions"] = regions;
  json arms = json::array();
  for (const auto& [name, xy] : t.scene.arm_bases) arms.push_back({{"name", name}, {"xy", xy}});
  scene["arm_bases"] = arms;

  json steps = json::array();
  for (const TraceStep& s : t.steps) steps.push_back(toJson(s));
  json events = json::array();
  for (const TraceEvent& e : t.events) events.push_back(toJson(e));
  json networks = json::array();
  for (const TraceNetwork& n : t.networks)
    networks.push_back({{"name", n.name}, {"first_graph", n.first_graph}, {"dot", n.dot}});
  const json doc = {{"trace_version", t.version},
                    {"domain", t.domain},
                    {"planner", t.planner},
                    {"world", t.world},
                    {"objects", t.objects},
                    {"seed", t.seed},
                    {"status", t.status},
                    {"depth", t.depth},
                    {"scene", scene},
                    {"steps", steps},
                    {"events", events},
                    {"networks", networks}};
  return doc.dump() + "\n";
}

RunTrace runTraceFromJson(const std::string& text, const std::string& source) {
  try {
    const json doc = json::parse(text);
    RunTrace t;
    t.version = doc.at("trace_version").get<int>();
    if (t.version != kRunTraceVersion)
      throw TraceError("trace_version " + std::to_string(t.version) + ": this build reads " +
                       std::to_string(kRunTraceVersion));
    t.domain = doc.at("domain").get<std::string>();
    t.planner = doc.at("planner").get<std::string>();
    t.world = doc.at("world").get<std::string>();
    t.objects = doc.at("objects").get<std::size_t>();
    t.seed = doc.at("seed").get<std::uint64_t>();
    t.status = doc.at("status").get<std::string>();
    t.depth = doc.at("depth").get<std::size_t>();
    const json& scene = doc.at("scene");
    t.scene.world = scene.at("world").get<std::string>();
    for (const json& r : scene.at("robots"))
      t.scene.robots.push_back({r.at("name").get<std::string>(), poseOf(r.at("base")),
                                r.at("variables").get<std::vector<std::string>>(),
                                r.at("start").get<std::vector<double>>(),
                                r.at("agents").get<std::vector<std::string>>()});
    for (const json& b : scene.at("fixed")) t.scene.fixed.push_back(bodyOf(b));
    for (const json& b : scene.at("objects")) t.scene.objects.push_back(bodyOf(b));
    for (const json& r : scene.at("regions"))
      t.scene.regions.push_back({r.at("name").get<std::string>(), poseOf(r.at("pose")),
                                 r.at("size").get<std::array<double, 2>>()});
    for (const json& a : scene.at("arm_bases"))
      t.scene.arm_bases.emplace_back(a.at("name").get<std::string>(),
                                     a.at("xy").get<std::array<double, 2>>());
    for (const json& s : doc.at("steps")) {
      TraceStep step;
      step.kind = s.at("kind").get<std::string>();
      step.agent = s.at("agent").get<std::string>();
      step.object = s.at("object").get<std::string>();
      step.succeeded = s.at("succeeded").get<bool>();
      step.depth = s.at("depth").get<std::size_t>();
      for (const json& w : s.at("path")) {
        TraceWaypoint waypoint{w.at("q").get<std::vector<double>>(), {}, {}};
        for (const json& h : w.at("held"))
          waypoint.held.push_back({h.at("name").get<std::string>(),
                                   h.at("agent").get<std::string>(), poseOf(h.at("pose"))});
        for (const json& m : w.at("moved"))
          waypoint.moved.push_back({m.at("name").get<std::string>(), poseOf(m.at("pose"))});
        step.path.push_back(std::move(waypoint));
      }
      for (const json& o : s.at("after"))
        step.after.push_back({o.at("name").get<std::string>(), o.at("location").get<std::string>(),
                              poseOf(o.at("pose"))});
      t.steps.push_back(std::move(step));
    }
    for (const json& e : doc.at("events")) {
      TraceEvent event;
      event.type = e.at("type").get<std::string>();
      event.before_step = e.at("before_step").get<std::size_t>();
      event.graph = e.at("graph").get<std::size_t>();
      event.configuration = e.value("configuration", std::int64_t{-1});
      event.arc = e.value("arc", std::string());
      event.result = e.value("result", std::string());
      event.actions = e.value("actions", std::vector<std::string>());
      event.grounded = e.value("grounded", std::vector<std::string>());
      event.note = e.value("note", std::string());
      t.events.push_back(std::move(event));
    }
    for (const json& n : doc.at("networks"))
      t.networks.push_back({n.at("name").get<std::string>(), n.at("first_graph").get<std::size_t>(),
                            n.at("dot").get<std::string>()});
    return t;
  } catch (const json::exception& e) {
    // nlohmann's messages name the byte (parse errors) or the missing key / wrong type.
    throw TraceError(source + ": not a run trace: " + e.what());
  } catch (const TraceError& e) {
    throw TraceError(source + ": " + e.what());
  }
}

}  // namespace tamp::domains
