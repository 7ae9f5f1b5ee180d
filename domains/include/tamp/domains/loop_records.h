#pragma once
// The run-record fields that come from the two TAMP loops' results, filled the same way for every
// domain: status, depth / plans, the task-planning split (docs/run_records.md).

#include "tamp/domains/run_record.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains {

/// From TMP-IDAN's loop; `kb_seconds`: the TMP interface's knowledge-base work. Calls
/// finishTaskPlanning().
void recordIdanLoop(const idan::TmpIdanResult& result, double kb_seconds, RunRecord& record);

/// From the PDDL loop; `writer_kb_seconds`: the problem writer's knowledge-base reads, KB work
/// (as TMP-IDAN's grounding of hyper-arcs is) taken out of grounding. Calls finishTaskPlanning().
void recordPddlLoop(const pddl::PddlTampResult& result, double writer_kb_seconds,
                    RunRecord& record);

}  // namespace tamp::domains
