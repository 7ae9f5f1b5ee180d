#pragma once
// `tamp render`: pictures and the replay page of a run trace (docs/run_traces.md), or the
// picture of a scene file; and the writing of a trace file (`tamp run --trace`).

#include <string>

#include "tamp/domains/run_trace.h"

namespace tamp::apps {

struct RenderOptions {
  std::string trace;       ///< run trace (JSON); or
  std::string scene;       ///< a scene file (geometry/scene/scene_json.h) drawn alone
  std::string out_dir;     ///< SVG + PNG pictures go here; empty: none
  std::string html;        ///< replay page to write; empty: none
  std::string robots_dir;  ///< URDF models; empty: the project's domains/robots
};

/// Writes what `options` asks for and lists it on stdout. Exit 0; 2 nothing asked; 3 a trace,
/// scene or three.js that cannot be read; the output that cannot be written also 3.
int runRender(const RenderOptions& options);

/// Writes `trace` as JSON to `path`. Throws OutputError when it cannot be written.
void writeTraceFile(const std::string& path, const domains::RunTrace& trace);

}  // namespace tamp::apps
