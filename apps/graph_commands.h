#pragma once
// `tamp demo` and `tamp graph ...`: the AND/OR graph network without a geometric world.

#include <string>

namespace tamp::apps {

struct DemoOptions {
  std::string spec;     ///< clutter graph spec
  std::string out_dot;  ///< where the network's DOT goes; an SVG is written beside it
  bool svg = true;      ///< render the SVG when Graphviz' `dot` is on the PATH
};

/// Grows a clutter network through a scripted sequence of motion-level outcomes (no motion,
/// execution failure, success), printing each Workflow 1 step, then the network. Exit code.
int runDemo(const DemoOptions& options);

struct GraphCheckOptions {
  std::string spec;
};
/// Loads and validates a spec (YAML or legacy) and prints what it holds. Exit code.
int runGraphCheck(const GraphCheckOptions& options);

struct GraphDotOptions {
  std::string spec;
  std::string out;  ///< "-" for stdout
};
/// Writes the DOT of one graph spec. Exit code.
int runGraphDot(const GraphDotOptions& options);

enum class SvgResult { kWritten, kNoGraphviz, kFailed };
/// Renders `dot_path` to `svg_path` with Graphviz' `dot` (run without a shell) when it is on the
/// PATH.
SvgResult renderSvg(const std::string& dot_path, const std::string& svg_path);

}  // namespace tamp::apps
