#include "plan_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "error_line.h"
#include "exit_codes.h"
#include "option_values.h"
#include "output_file.h"
#include "tamp/common/data_dir.h"
#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"
#include "tamp/common/text_file.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/adl_normaliser.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/solve.h"

namespace tamp::apps {

namespace {

// "memory limit of 4G" when one was given; "memory limit (none given: the machine's)" else.
std::string memoryLimitText(const std::string& limit) {
  return limit.empty() ? "memory limit (none was given: the machine ran out)"
                       : "memory limit of " + limit;
}

// JSON text of `j`; names read from a PDDL file need not be UTF-8, so bytes that are not are
// shown as U+FFFD instead of making the dump throw.
std::string dumpJson(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

int runPlan(const PlanOptions& options) {
  using namespace tamp::pddl;
  ResourceLimits limits;
  if (!options.memory_limit.empty()) {
    std::string error;
    const auto bytes = parseMemorySize(options.memory_limit, error);
    if (!bytes) {
      printError("tamp plan: --memory-limit " + error);
      return kExitUsage;
    }
    limits.memory_bytes = *bytes;
  }
  const SolveConfig config{options.search, options.heuristic, options.weight, options.preferred};
  double parse_s = 0;
  SolveResult result;
  try {
    const Stopwatch parsing;
    ParseOptions parse_options;
    parse_options.strict = options.strict;
    if (options.time_limit_s > 0) parse_options.deadline = Deadline::in(options.time_limit_s);
    const Domain domain = parseDomainFile(options.domain_file, parse_options);
    const Problem problem = parseProblemFile(options.problem_file, domain, parse_options);
    for (const auto* warnings : {&domain.warnings, &problem.warnings})
      for (const std::string& w : *warnings) std::cerr << w << "\n";
    parse_s = parsing.seconds();
    // The time limit covers parsing too; what parsing left (however little) goes to solve.
    if (options.time_limit_s > 0)
      limits.time_seconds = std::max(options.time_limit_s - parse_s, 1e-9);
    result = solve(domain, problem, config, limits);
  } catch (const PddlError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const ParseTimeLimit& e) {
    if (options.json) {
      nlohmann::json j;
      j["status"] = toString(domains::RunStatus::kTimeLimit);
      j["phase"] = "parsing";
      std::cout << dumpJson(j) << "\n";
    }
    std::ostringstream message;
    message << "tamp plan: time limit of " << options.time_limit_s << " s reached while parsing ("
            << e.what() << ")";
    printError(message.str());
    return kExitLimit;
  } catch (const std::bad_alloc&) {
    // Parsing ran out; grounding and search report this themselves.
    std::cerr << "tamp plan: " << memoryLimitText(options.memory_limit)
              << " reached before the search\n";
    return kExitLimit;
  }
  const domains::RunStatus status = domains::runStatusOf(result.status);
  const std::string status_name(toString(status));

  if (result.phase == SolvePhase::kGrounding && result.status != SearchStatus::kSolved) {
    if (options.json) {
      nlohmann::json j;
      j["status"] = status_name;
      j["phase"] = "grounding";
      j["parse_s"] = parse_s;
      j["grounding_s"] = result.grounding_seconds;
      std::cout << dumpJson(j) << "\n";
    }
    if (result.status == SearchStatus::kTimeout)
      std::cerr << "tamp plan: time limit of " << options.time_limit_s
                << " s reached while grounding\n";
    else
      std::cerr << "tamp plan: " << memoryLimitText(options.memory_limit)
                << " reached while grounding\n";
    return exitCodeOf(status);
  }

  const GroundTask& task = *result.task;
  const GroundingStats& g = task.stats();
  const SearchStatistics& s = result.stats;
  const std::size_t peak = peakResidentBytes();
  const bool solved = result.status == SearchStatus::kSolved;
  if (solved && !result.planValidated()) {
    std::cerr << "tamp plan: internal error: the search returned an invalid plan: "
              << result.validation.error << "\n";
    return kExitInternalError;
  }

  if (options.json) {
    nlohmann::json j;
    j["planner"] = result.planner;
    j["domain_file"] = options.domain_file;
    j["problem_file"] = options.problem_file;
    j["status"] = status_name;
    j["plan"] = nlohmann::json::array();
    for (int op : result.plan)
      if (!isAuxiliaryOperator(task.op(op).name)) j["plan"].push_back(task.op(op).name);
    j["cost"] = solved ? nlohmann::json(result.cost) : nlohmann::json(nullptr);
    j["plan_valid"] = solved;
    j["unit_cost"] = task.unitCost();
    j["parse_s"] = parse_s;
    j["grounding_s"] = result.grounding_seconds;
    j["search_s"] = s.seconds;
    j["atoms"] = g.fluent_atoms;
    j["static_atoms"] = g.static_atoms;
    j["operators"] = g.operators;
    j["irrelevant_atoms"] = g.irrelevant_atoms;
    j["irrelevant_operators"] = g.irrelevant_operators;
    j["initial_h"] =
        s.initial_h == Heuristic::kDeadEnd ? nlohmann::json(nullptr) : nlohmann::json(s.initial_h);
    j["expanded"] = s.expanded;
    j["generated"] = s.generated;
    j["evaluated"] = s.evaluated;
    j["reopened"] = s.reopened;
    j["dead_ends"] = s.dead_ends;
    j["registered_states"] = s.registered_states;
    j["bytes_per_state"] = s.bytes_per_state;
    j["unpacked_bytes_per_state"] = s.unpacked_bytes_per_state;
    j["state_variables"] = s.state_variables;
    j["search_bytes"] = s.search_bytes;
    j["peak_memory_mb"] = static_cast<double>(peak) / (1024.0 * 1024.0);
    std::cout << dumpJson(j) << "\n";
  } else {
    std::cout << "; parse " << parse_s << " s, grounding " << result.grounding_seconds
              << " s: " << g.fluent_atoms << " atoms (" << g.static_atoms
              << " static compiled away), " << g.operators << " operators, " << g.relaxed_iterations
              << " relaxed-reachability passes; relevance analysis dropped " << g.irrelevant_atoms
              << " atoms and " << g.irrelevant_operators << " operators\n";
    for (int op : result.plan)
      if (!isAuxiliaryOperator(task.op(op).name)) std::cout << task.op(op).name << "\n";
    std::cout << "; search " << result.planner << ": " << status_name << " in " << s.seconds
              << " s; initial h "
              << (s.initial_h == Heuristic::kDeadEnd ? std::string("dead end")
                                                     : std::to_string(s.initial_h))
              << "; expanded " << s.expanded << ", generated " << s.generated << ", evaluated "
              << s.evaluated << ", reopened " << s.reopened << ", dead ends " << s.dead_ends
              << "\n";
    std::cout << "; states " << s.registered_states << ", bytes per state " << s.bytes_per_state
              << " (" << s.state_variables << " variables; " << s.unpacked_bytes_per_state
              << " at one bit per atom)"
              << ", search data " << s.search_bytes / 1024 << " KiB, peak memory "
              << peak / (1024 * 1024) << " MiB\n";
    if (solved)
      std::cout << "; cost = " << result.cost
                << (task.unitCost() ? " (unit cost)" : " (general cost)") << ", plan length "
                << std::count_if(result.plan.begin(), result.plan.end(),
                                 [&](int op) { return !isAuxiliaryOperator(task.op(op).name); })
                << ", validated\n";
  }
  switch (status) {
    case domains::RunStatus::kUnsolvable:
      std::cerr << "tamp plan: " << options.problem_file << ": the problem is unsolvable\n";
      break;
    case domains::RunStatus::kTimeLimit:
      std::cerr << "tamp plan: time limit of " << options.time_limit_s << " s reached\n";
      break;
    case domains::RunStatus::kMemoryLimit:
      std::cerr << "tamp plan: " << memoryLimitText(options.memory_limit) << " reached\n";
      break;
    default:
      break;
  }
  return exitCodeOf(status);
}

int runPddlWrite(const PddlWriteOptions& options) {
  namespace fs = std::filesystem;
  using namespace tamp::pddl;
  try {
    const std::string encoding = options.encoding.empty()
                                     ? domains::pddl_writers::encodingNames(options.domain).front()
                                     : options.encoding;
    const std::string source =
        common::domainsDir() + "/" + domains::pddl_writers::domainFile(options.domain, encoding);
    if (options.domain != "clutter" &&
        (options.relevant_only || options.world != domains::WorldKind::kSymbolic)) {
      std::cerr << "tamp pddl-write: --relevant-only and --world apply to clutter only\n";
      return kExitUsage;
    }
    if (options.domain != "kitchen" && options.radishes >= 0) {
      std::cerr << "tamp pddl-write: --radishes applies to kitchen only\n";
      return kExitUsage;
    }
    if (const int most = domains::maxPddlProblemSize(options.domain); options.size > most) {
      printError("tamp pddl-write: --size " + std::to_string(options.size) + ": " + options.domain +
                 " problems are written for at most " + std::to_string(most) +
                 " (a larger one would pass the 64 MiB every reader accepts; docs/input_files.md)");
      return kExitUsage;
    }
    const std::string problem =
        domains::writePddlProblem({options.domain, encoding, options.size, options.seed,
                                   options.world, options.relevant_only, options.radishes});
    if (problem.size() > common::kMaxInputFileBytes) {
      printError("tamp pddl-write: the " + options.domain + " problem of size " +
                 std::to_string(options.size) + " is " + std::to_string(problem.size() >> 20) +
                 " MiB, above the 64 MiB every reader accepts: not written");
      return kExitBadInput;
    }
    const std::string domain_text = readTextFile(source);
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    const std::string stem = options.out_dir + "/" + options.domain + "-" + encoding;
    const std::string domain_out = stem + "-domain.pddl";
    const std::string variant =
        std::string(options.relevant_only ? "-rel" : "") +
        (options.world == domains::WorldKind::kGeometric ? "-geometric" : "") +
        (options.radishes >= 0 ? "-r" + std::to_string(options.radishes) : "");
    const std::string problem_out = stem + variant + "-" + std::to_string(options.size) + "-" +
                                    std::to_string(options.seed) + ".pddl";
    for (const auto& [path, text] :
         {std::pair{domain_out, domain_text}, std::pair{problem_out, problem}}) {
      OutputFile out(path, OutputFile::Mode::kTruncate);
      out.stream() << text;
      out.close();
    }
    std::cout << domain_out << "\n" << problem_out << "\n";
    return kExitOk;
  } catch (const PddlError& e) {
    printError(std::string("tamp pddl-write: ") + e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    printError(std::string("tamp pddl-write: error: ") + e.what());
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
