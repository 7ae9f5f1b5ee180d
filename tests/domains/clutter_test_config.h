#pragma once
// The run configuration the clutter tests share: `objects` on the table, `seed`, failures on/off.
#include "tamp/domains/clutter/clutter_runs.h"

namespace tamp::domains::clutter {

inline ClutterRunConfig testConfig(std::size_t objects, std::uint64_t seed, bool failures) {
  ClutterRunConfig c;
  c.instance.objects = objects;
  c.instance.seed = seed;
  c.failures = failures;
  return c;
}

}  // namespace tamp::domains::clutter
