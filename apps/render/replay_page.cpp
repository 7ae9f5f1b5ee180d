#include "replay_page.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tamp/common/text_file.h"

namespace tamp::apps::render {

// The page's HTML, with the @...@ markers filled in below (generated from replay_page.html).
extern const char* const kReplayPageTemplate;

namespace {

using nlohmann::json;

json shapeJson(const domains::TraceShape& s) {
  return {{"type", s.type}, {"size", s.size}, {"radius", s.radius}, {"length", s.length}};
}

json bodyJson(const domains::TraceBody& b) {
  return {
      {"name", b.name}, {"role", b.role}, {"shape", shapeJson(b.shape)}, {"pose", pose7(b.pose)}};
}

std::string readThreeFile(const std::string& path) {
  try {
    return common::readTextFile(path, std::uintmax_t{1} << 26);
  } catch (const std::exception& e) {
    throw ThreeJsMissing(path +
                         ": cannot read three.js (Debian package libjs-three; "
                         "scripts/install_deps.sh installs it): " +
                         e.what());
  }
}

// `text` with the first `marker` replaced by `value`.
void fill(std::string& text, const std::string& marker, const std::string& value) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("replay page: no marker " + marker);
  text.replace(at, marker.size(), value);
}

}  // namespace

std::string defaultThreeDir() {
  const char* dir = std::getenv("TAMP_THREE_DIR");
  return dir && *dir ? dir : "/usr/share/javascript/three";
}

std::string replayData(const domains::RunTrace& trace, const ReplayFrames& frames) {
  json data;
  data["meta"] = {{"planner", trace.planner}, {"world", trace.world},   {"objects", trace.objects},
                  {"seed", trace.seed},       {"status", trace.status}, {"depth", trace.depth}};
  data["fps"] = 12;
  // From in front of the table and to the robot's right (the robot looks along +x in the
  // geometric world, along +y in the symbolic one), so the robot does not hide the table.
  data["eye"] = trace.world == "symbolic" ? json::array({0.9, -0.6}) : json::array({1.0, -0.9});
  data["fixed"] = json::array();
  for (const domains::TraceBody& b : trace.scene.fixed) data["fixed"].push_back(bodyJson(b));
  data["objects"] = json::array();
  for (const domains::TraceBody& b : trace.scene.objects) data["objects"].push_back(bodyJson(b));
  data["regions"] = json::array();
  for (const domains::TraceRegion& r : trace.scene.regions)
    data["regions"].push_back({{"name", r.name}, {"pose", pose7(r.pose)}, {"size", r.size}});
  data["links"] = json::array();
  for (const LinkShapes& l : frames.links) {
    json shapes = json::array();
    for (const domains::TraceLinkShape& s : l.shapes)
      shapes.push_back({{"shape", shapeJson(s.shape)}, {"origin", pose7(s.origin)}});
    data["links"].push_back({{"name", l.link}, {"shapes", shapes}});
  }
  data["initial"] = frames.initial;
  data["after"] = frames.after;
  data["frames"] = json::array();
  for (const ReplayFrame& f : frames.frames) {
    json moving = json::array();
    for (const auto& [i, p] : f.moving) moving.push_back({i, p});
    data["frames"].push_back({{"s", f.step}, {"e", f.end}, {"l", f.links}, {"h", moving}});
  }
  data["steps"] = json::array();
  for (const domains::TraceStep& s : trace.steps)
    data["steps"].push_back({{"kind", s.kind},
                             {"agent", s.agent},
                             {"object", s.object},
                             {"succeeded", s.succeeded},
                             {"depth", s.depth}});
  data["events"] = json::array();
  for (const domains::TraceEvent& e : trace.events) {
    std::string text = e.type + " " + std::to_string(e.graph);
    if (!e.arc.empty()) text += " " + e.arc;
    if (!e.result.empty()) text += ": " + e.result;
    if (e.type == "plan") text += " (" + std::to_string(e.actions.size()) + " actions)";
    data["events"].push_back({{"before", e.before_step}, {"text", text}});
  }
  // What the trace itself says of the end, for the page's self-test: every object's pose after
  // the last step.
  json final = json::array();
  for (std::size_t i = 0; i < trace.scene.objects.size(); ++i) {
    if (trace.steps.empty()) {
      final.push_back(pose7(trace.scene.objects[i].pose));
      continue;
    }
    const auto& after = trace.steps.back().after;
    const auto it = std::find_if(after.begin(), after.end(), [&](const auto& s) {
      return s.name == trace.scene.objects[i].name;
    });
    if (it == after.end())
      final.push_back(nullptr);
    else
      final.push_back(pose7(it->pose));
  }
  data["final"] = final;
  std::string text = data.dump();
  // "</" would end the <script> element the data sits in.
  for (auto at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string replayPage(const domains::RunTrace& trace, const ReplayFrames& frames,
                       const std::string& three_dir) {
  std::string page = kReplayPageTemplate;
  fill(page, "@TITLE@",
       "replay: " + trace.planner + ", " + trace.world + ", " + std::to_string(trace.objects) +
           " objects, seed " + std::to_string(trace.seed));
  // Markers are filled before the large inserts, so no search runs through three.js.
  const std::string data = replayData(trace, frames);
  const auto data_at = page.find("@TRACE_DATA@");
  page.replace(data_at, 12, data);
  const std::string controls = readThreeFile(three_dir + "/examples/js/controls/OrbitControls.js");
  fill(page, "@ORBIT_CONTROLS_JS@", controls);
  fill(page, "@THREE_JS@", readThreeFile(three_dir + "/three.min.js"));
  return page;
}

}  // namespace tamp::apps::render
