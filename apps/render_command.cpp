#include "render_command.h"

#include <filesystem>
#include <iostream>

#include "error_line.h"
#include "exit_codes.h"
#include "graph_commands.h"
#include "output_file.h"
#include "render/replay_frames.h"
#include "render/replay_page.h"
#include "render/top_down_svg.h"
#include "tamp/common/data_dir.h"
#include "tamp/common/process.h"
#include "tamp/common/text_file.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/scene/scene_json.h"

namespace tamp::apps {
namespace {

void writeFile(const std::string& path, const std::string& text) {
  OutputFile file(path, OutputFile::Mode::kTruncate);
  file.stream() << text;
  file.close();
  std::cout << "wrote " << path << "\n";
}

// The PNG beside an SVG, with librsvg's rsvg-convert when it is on the PATH.
void writePng(const std::string& svg) {
  const std::string png = svg.substr(0, svg.size() - 4) + ".png";
  const common::ProcessResult r =
      common::runProcess({"rsvg-convert", "--background-color=white", "-o", png, svg}, "", "", 60);
  if (!r.started)
    std::cerr << "tamp render: no rsvg-convert on the PATH (Debian package librsvg2-bin): " << png
              << " not written\n";
  else if (r.exit_code != 0)
    std::cerr << "tamp render: rsvg-convert failed on " << svg << "\n";
  else
    std::cout << "wrote " << png << "\n";
}

// The network's DOT beside `svg`, and the SVG from Graphviz when it is on the PATH.
void writeNetworkPicture(const std::string& network_dot, const std::string& svg) {
  const std::string dot = svg.substr(0, svg.size() - 4) + ".dot";
  writeFile(dot, network_dot);
  switch (renderSvg(dot, svg)) {
    case SvgResult::kWritten:
      // No PNG: a deep network's picture is large, and rasterising it costs seconds.
      std::cout << "wrote " << svg << "\n";
      break;
    case SvgResult::kNoGraphviz:
      std::cerr << "tamp render: no Graphviz `dot` on the PATH: " << svg << " not written\n";
      break;
    case SvgResult::kFailed:
      std::cerr << "tamp render: dot failed on " << dot << "\n";
      break;
  }
}

void writePictures(const domains::RunTrace& trace, const render::ReplayFrames& frames,
                   const std::string& dir, bool scene_only) {
  std::filesystem::create_directories(dir);
  const std::string start = dir + (scene_only ? "/scene.svg" : "/start.svg");
  writeFile(start, render::topDownSvg(trace, frames, render::SceneMoment::kStart));
  writePng(start);
  if (scene_only) return;
  const std::string end = dir + "/end.svg";
  writeFile(end, render::topDownSvg(trace, frames, render::SceneMoment::kEnd));
  writePng(end);
  // PDDL runs grow no network; a multi-robot run one per robot and task: network_1.svg, ...
  const auto& networks = trace.networks;
  for (std::size_t n = 0; n < networks.size(); ++n)
    writeNetworkPicture(
        networks[n].dot,
        dir + (networks.size() == 1 ? std::string("/network.svg")
                                    : "/network_" + std::to_string(n + 1) + ".svg"));
}

}  // namespace

void writeTraceFile(const std::string& path, const domains::RunTrace& trace) {
  OutputFile file(path, OutputFile::Mode::kTruncate);
  file.stream() << domains::runTraceToJson(trace);
  file.close();
}

int runRender(const RenderOptions& o) {
  if (o.trace.empty() == o.scene.empty()) {
    printError("tamp render: give a TRACE file or --scene FILE (one of them)");
    return kExitUsage;
  }
  if (o.out_dir.empty() && o.html.empty()) {
    printError("tamp render: nothing to write: give --out DIR and/or --html FILE");
    return kExitUsage;
  }
  if (!o.scene.empty() && !o.html.empty()) {
    printError("tamp render: --html needs a trace (a scene file has nothing to replay)");
    return kExitUsage;
  }
  try {
    domains::RunTrace trace;
    if (!o.scene.empty()) {
      trace.world = "geometric";
      trace.planner = "scene " + std::filesystem::path(o.scene).filename().string();
      trace.scene = domains::traceSceneOf(geometry::loadScene(o.scene));
      trace.objects = trace.scene.objects.size();
    } else {
      trace = domains::runTraceFromJson(common::readTextFile(o.trace, std::uintmax_t{1} << 32),
                                        o.trace);
    }
    const std::string robots =
        o.robots_dir.empty() ? common::domainsDir() + "/robots" : o.robots_dir;
    const render::ReplayFrames frames = render::replayFrames(trace, robots);
    if (!o.out_dir.empty()) writePictures(trace, frames, o.out_dir, !o.scene.empty());
    if (!o.html.empty())
      writeFile(o.html, render::replayPage(trace, frames, render::defaultThreeDir()));
    return kExitOk;
  } catch (const domains::TraceError& e) {
    printError(std::string("tamp render: error: ") + e.what());
  } catch (const geometry::GeometryError& e) {
    printError(std::string("tamp render: error: ") + e.what());
  } catch (const common::FileReadError& e) {
    printError(std::string("tamp render: error: ") + e.what());
  } catch (const OutputError& e) {
    printError(std::string("tamp render: error: ") + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    printError(std::string("tamp render: error: ") + e.what());
  } catch (const render::ThreeJsMissing& e) {
    printError(std::string("tamp render: error: ") + e.what());
  }
  return kExitBadInput;
}

}  // namespace tamp::apps
