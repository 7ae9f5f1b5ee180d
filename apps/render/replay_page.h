#pragma once
// The replay page: one static HTML file (no server) with the trace's frames embedded and
// three.js inlined (Debian's libjs-three, read from `three_dir` at render time), which shows the
// scene in 3-D and replays the run: play/pause, step by primitive, a time slider, the current
// primitive and the network depth as text. Opened with `#test` it runs the browser test's checks
// itself and writes their results as JSON into its #test-result element
// (tests/apps/test_replay_page_browser.py).

#include <stdexcept>
#include <string>

#include "replay_frames.h"
#include "tamp/domains/run_trace.h"

namespace tamp::apps::render {

/// three.js could not be read; the message names the file and the package.
class ThreeJsMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where three.min.js and examples/js/controls/OrbitControls.js are (libjs-three's folder).
std::string defaultThreeDir();

/// The page of `trace` with `frames` (replayFrames). Throws ThreeJsMissing when three.js cannot
/// be read.
std::string replayPage(const domains::RunTrace& trace, const ReplayFrames& frames,
                       const std::string& three_dir);

/// The frames as the page's data (JSON text, safe inside a <script> element).
std::string replayData(const domains::RunTrace& trace, const ReplayFrames& frames);

}  // namespace tamp::apps::render
