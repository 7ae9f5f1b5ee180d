// Grounding alone, one task per process: parse DOMAIN and PROBLEM, ground them (with an optional
// time limit, as `tamp plan` does), print one JSON line: grounding seconds, the process's peak
// resident memory after grounding (parse and grounding, no search), the task's size, and an FNV
// digest of its atoms and operators in order, so that two builds can be shown to ground the same
// task. Measures what `tamp plan --json` reports as grounding_s without running a search.
// Run: build/bench/pddl/bench_grounding DOMAIN PROBLEM [TIME_LIMIT_S]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"

namespace {

struct Digest {
  std::uint64_t value = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) value = (value ^ c) * 1099511628211ull;
    value = (value ^ 0xffu) * 1099511628211ull;
  }
  void add(long long v) { add(std::to_string(v)); }
};

std::uint64_t digestOf(const tamp::pddl::GroundTask& task) {
  Digest d;
  for (int a = 0; a < task.numAtoms(); ++a) d.add(task.atomName(a));
  for (const tamp::pddl::Operator& o : task.operators()) {
    d.add(o.name);
    d.add(o.cost);
    for (const auto* list : {&o.precondition, &o.negative_precondition, &o.add, &o.del}) {
      d.add("|");
      for (int a : *list) d.add(a);
    }
    for (const tamp::pddl::ConditionalEffect& e : o.conditional) {
      d.add("when");
      for (int a : e.condition) d.add(a);
      d.add("not");
      for (int a : e.negative_condition) d.add(a);
      d.add(e.is_add ? e.atom : -1 - e.atom);
    }
  }
  for (int a : task.initial()) d.add(a);
  for (int a : task.goal()) d.add(a);
  return d.value;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: bench_grounding DOMAIN PROBLEM [TIME_LIMIT_S]\n");
    return 2;
  }
  using namespace tamp::pddl;
  const Domain domain = parseDomainFile(argv[1]);
  const Problem problem = parseProblemFile(argv[2], domain);
  ResourceLimits limits;
  if (argc == 4) limits.time_seconds = std::atof(argv[3]);
  tamp::Stopwatch watch;
  const GroundingResult result = ground(domain, problem, limits);
  const double seconds = watch.seconds();
  const double peak_mb = static_cast<double>(tamp::peakResidentBytes()) / (1024.0 * 1024.0);
  if (!result.task) {
    std::printf("{\"status\":\"limit\",\"grounding_s\":%.3f,\"peak_memory_mb\":%.1f}\n", seconds,
                peak_mb);
    return 5;
  }
  const GroundTask& task = *result.task;
  std::printf(
      "{\"status\":\"grounded\",\"grounding_s\":%.3f,\"peak_memory_mb\":%.1f,\"atoms\":%d,"
      "\"operators\":%d,\"passes\":%d,\"digest\":\"%016llx\"}\n",
      seconds, peak_mb, task.numAtoms(), task.numOperators(), task.stats().relaxed_iterations,
      static_cast<unsigned long long>(digestOf(task)));
  return 0;
}
