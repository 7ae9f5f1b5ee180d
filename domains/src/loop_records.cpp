#include "tamp/domains/loop_records.h"

namespace tamp::domains {

void recordIdanLoop(const idan::TmpIdanResult& result, double kb_seconds, RunRecord& r) {
  r.status = result.memory_limit_reached ? RunStatus::kMemoryLimit
             : result.time_limit_reached ? RunStatus::kTimeLimit
                                         : runStatusOf(result.status);
  r.depth = result.depth;
  r.retry_graphs = result.retry_graphs;
  r.tp_graph_s = result.graph_seconds;
  r.tp_search_s = result.search_seconds;
  r.kb_time_s = kb_seconds;
  finishTaskPlanning(r);
}

void recordPddlLoop(const pddl::PddlTampResult& result, double writer_kb_seconds, RunRecord& r) {
  r.status = runStatusOf(result.status);
  r.plans = result.plans;
  r.replans = result.plans > 0 ? result.plans - 1 : 0;
  r.kb_time_s = writer_kb_seconds + result.binding_seconds;
  r.tp_grounding_s = result.grounding_seconds - writer_kb_seconds;
  r.tp_search_s = result.search_seconds;
  finishTaskPlanning(r);
  r.states_expanded = result.states_expanded;
  r.states_generated = result.states_generated;
  r.states_registered = result.states_registered;
}

}  // namespace tamp::domains
