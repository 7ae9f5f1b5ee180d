#include "tamp/domains/run_record.h"

#include <sys/resource.h>

#include <nlohmann/json.hpp>

namespace tamp::domains {

double peakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kB
}

void finishTaskPlanning(RunRecord& r) {
  r.tp_core_s = r.tp_graph_s + r.tp_search_s + r.tp_grounding_s;
  r.tp_time_s = r.tp_core_s + r.kb_time_s;
}

void writeJsonLine(std::ostream& out, const RunRecord& r) {
  nlohmann::ordered_json j;
  j["schema"] = 2;
  j["code_version"] = codeVersion();
  j["domain"] = r.domain;
  j["planner"] = r.planner;
  j["planner_options"] = r.planner_options;
  j["world"] = std::string(toString(r.world));
  j["objects"] = r.objects;
  j["seed"] = r.seed;
  j["failures"] = r.failures;
  j["status"] = std::string(toString(r.status));
  j["depth"] = r.depth;
  j["plans"] = r.plans;
  j["retry_graphs"] = r.retry_graphs;
  j["tp_time_s"] = r.tp_time_s;
  j["tp_core_s"] = r.tp_core_s;
  j["tp_graph_s"] = r.tp_graph_s;
  j["tp_search_s"] = r.tp_search_s;
  j["tp_grounding_s"] = r.tp_grounding_s;
  j["replans"] = r.replans;
  j["kb_time_s"] = r.kb_time_s;
  j["mp_time_s"] = r.mp_time_s;
  j["mp_attempts"] = r.mp_attempts;
  j["executions"] = r.executions;
  j["execution_failures"] = r.execution_failures;
  j["objects_rearranged"] = r.objects_rearranged;
  j["blocking_set_size"] = r.blocking_set_size;
  j["states_expanded"] = r.states_expanded;
  j["states_generated"] = r.states_generated;
  j["states_registered"] = r.states_registered;
  j["reachable_states"] = r.reachable_states;
  j["hyperarcs_evaluated"] = r.hyperarcs_evaluated;
  j["error"] = r.error;
  j["peak_memory_mb"] = r.peak_memory_mb;
  j["wall_time_s"] = r.wall_time_s;
  j["learned_blockers"] = r.learned_blockers;
  j["no_motion_noted"] = r.no_motion_noted;
  j["blocking_set_known"] = r.blocking_set_known;
  j["dropped_blockers"] = r.dropped_blockers;
  // Last, so the columns before it keep their order; {} where nothing counts failures.
  j["mp_failures"] = nlohmann::ordered_json::object();
  for (const auto& [cause, n] : r.mp_failures) j["mp_failures"][cause] = n;
  j["agents"] = nlohmann::ordered_json::array();
  for (const AgentMotionFigures& a : r.agents)
    j["agents"].push_back({{"agent", a.agent},
                           {"mp_time_s", a.mp_time_s},
                           {"mp_attempts", a.mp_attempts},
                           {"executions", a.executions}});
  if (r.domain_fields.is_object())
    for (const auto& [key, value] : r.domain_fields.items()) j[key] = value;
  out << j.dump() << '\n';
}

}  // namespace tamp::domains
