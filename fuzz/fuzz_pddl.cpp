// libFuzzer target: PDDL parser + ADL normaliser + grounder. An input is a domain, optionally
// followed by the line kProblemMarker and a problem (a `;` line, so a seed is still PDDL). Bad
// input must end in PddlError; anything else (another exception, a crash, a sanitizer report, a
// hang past the grounding limit) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tamp/common/text_file.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"

namespace {
constexpr const char* kProblemMarker = "\n;;;; problem\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tamp::pddl;
  const std::string text =
      tamp::common::normaliseText(std::string(reinterpret_cast<const char*>(data), size));
  const std::size_t cut = text.find(kProblemMarker);
  try {
    const Domain domain = parseDomain(text.substr(0, cut), "fuzz-domain.pddl");
    if (cut == std::string::npos) return 0;
    const Problem problem = parseProblem(text.substr(cut + std::string(kProblemMarker).size()),
                                         domain, "fuzz-problem.pddl");
    ResourceLimits limits;
    limits.time_seconds = 2.0;
    limits.memory_bytes = std::size_t{1} << 30;
    (void)ground(domain, problem, limits);
  } catch (const PddlError&) {
  }
  return 0;
}
