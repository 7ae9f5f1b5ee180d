#pragma once
// One run of a planner on a clutter instance in the symbolic world, turned into a RunRecord.
// The instance, the failure model and its seed are the same for every planner.

#include <string>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/clutter/symbolic_clutter_world.h"
#include "tamp/domains/run_record.h"

namespace tamp::domains::clutter {

struct ClutterRunConfig {
  ClutterInstanceOptions instance;
  bool failures = false;             ///< the execution-failure model on or off
  FailureModel failure_model = FailureModel::experiments();
  int candidates = 2;                ///< candidate motions per transition (Workflow 1's P)
  std::size_t depth_limit = 10'000;  ///< TMP-IDAN's network depth limit
  std::string graph_spec;            ///< clutter graph spec (default: the domain's)
};

/// The domain's clutter graph spec.
std::string defaultClutterGraphSpec();

/// TMP-IDAN (Workflow 1) on `instance`. Stores where every object ended in `final_locations`
/// when given.
RunRecord runClutterIdan(const ClutterInstance& instance, const ClutterRunConfig& config,
                         std::vector<Location>* final_locations = nullptr);
/// The same on the instance generated from `config.instance`.
RunRecord runClutterIdan(const ClutterRunConfig& config,
                         std::vector<Location>* final_locations = nullptr);

}  // namespace tamp::domains::clutter
