#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exit_codes.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/adl_normaliser.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/memory_usage.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::apps {

std::optional<std::size_t> parseMemorySize(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t pos = 0;
  double value = 0;
  try {
    value = std::stod(text, &pos);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const std::string suffix = text.substr(pos);
  double factor = 1;
  if (suffix == "K" || suffix == "k")
    factor = 1024.0;
  else if (suffix == "M" || suffix == "m")
    factor = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "g")
    factor = 1024.0 * 1024 * 1024;
  else if (!suffix.empty())
    return std::nullopt;
  if (value <= 0) return std::nullopt;
  return static_cast<std::size_t>(value * factor);
}

int runPlan(const PlanOptions& options) {
  using namespace tamp::pddl;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  SearchOptions search_options;
  std::unique_ptr<GroundTask> task;
  std::unique_ptr<Heuristic> heuristic;
  double parse_s = 0, ground_s = 0;
  try {
    search_options.algorithm = parseSearchAlgorithm(options.search);
    if (!options.memory_limit.empty()) {
      const auto bytes = parseMemorySize(options.memory_limit);
      if (!bytes) {
        std::cerr << "tamp plan: --memory-limit '" << options.memory_limit
                  << "': expected a size such as 4G or 512M\n";
        return kExitUsage;
      }
      search_options.limits.memory_bytes = *bytes;
    }
    const auto t0 = Clock::now();
    const ParseOptions parse_options{options.strict};
    const Domain domain = parseDomainFile(options.domain_file, parse_options);
    const Problem problem = parseProblemFile(options.problem_file, domain, parse_options);
    for (const auto* warnings : {&domain.warnings, &problem.warnings})
      for (const std::string& w : *warnings) std::cerr << w << "\n";
    const auto t1 = Clock::now();
    parse_s = seconds(t0, t1);
    ResourceLimits grounding_limits = search_options.limits;
    if (options.time_limit_s > 0)
      grounding_limits.time_seconds = std::max(options.time_limit_s - parse_s, 1e-9);
    GroundingResult grounded = ground(domain, problem, grounding_limits);
    const auto t2 = Clock::now();
    ground_s = seconds(t1, t2);
    if (grounded.status != GroundingStatus::kGrounded) {
      const bool timeout = grounded.status == GroundingStatus::kTimeout;
      if (options.json) {
        nlohmann::json j;
        j["status"] = timeout ? "timeout" : "memory-limit";
        j["phase"] = "grounding";
        j["parse_s"] = parse_s;
        j["grounding_s"] = ground_s;
        std::cout << j.dump() << "\n";
      }
      if (timeout)
        std::cerr << "tamp plan: time limit of " << options.time_limit_s
                  << " s reached while grounding\n";
      else
        std::cerr << "tamp plan: memory limit of " << options.memory_limit
                  << " reached while grounding\n";
      return kExitLimit;
    }
    task = std::make_unique<GroundTask>(std::move(*grounded.task));
    heuristic = makeHeuristic(
        search_options.algorithm == SearchAlgorithm::kUniformCost ? "blind" : options.heuristic,
        *task);
    if (options.time_limit_s > 0) {
      search_options.limits.time_seconds = options.time_limit_s - parse_s - ground_s;
      if (search_options.limits.time_seconds <= 0) search_options.limits.time_seconds = 1e-9;
    }
  } catch (const PddlError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    // Parsing or building the heuristic ran out; grounding and search report this themselves.
    std::cerr << "tamp plan: memory limit"
              << (options.memory_limit.empty() ? "" : " of " + options.memory_limit)
              << " reached before the search\n";
    return kExitLimit;
  }

  const SearchResult result = eagerSearch(*task, heuristic.get(), search_options);
  const GroundingStats& g = task->stats();
  const SearchStatistics& s = result.stats;
  const std::size_t peak = peakResidentBytes();

  PlanValidation validation;
  if (result.status == SearchStatus::kSolved) {
    validation = validatePlan(*task, result.plan);
    if (!validation.valid || validation.cost != result.cost) {
      std::cerr << "tamp plan: internal error: the search returned an invalid plan: "
                << validation.error << "\n";
      return kExitInternalError;
    }
  }
  const std::string planner = search_options.algorithm == SearchAlgorithm::kUniformCost
                                  ? "ucs"
                                  : options.search + "-" + heuristic->name();

  if (options.json) {
    nlohmann::json j;
    j["planner"] = planner;
    j["domain_file"] = options.domain_file;
    j["problem_file"] = options.problem_file;
    j["status"] = toString(result.status);
    j["plan"] = nlohmann::json::array();
    for (int op : result.plan)
      if (!isAuxiliaryOperator(task->op(op).name)) j["plan"].push_back(task->op(op).name);
    j["cost"] = result.status == SearchStatus::kSolved ? nlohmann::json(result.cost)
                                                       : nlohmann::json(nullptr);
    j["plan_valid"] = result.status == SearchStatus::kSolved;
    j["unit_cost"] = task->unitCost();
    j["parse_s"] = parse_s;
    j["grounding_s"] = ground_s;
    j["search_s"] = s.seconds;
    j["atoms"] = g.fluent_atoms;
    j["static_atoms"] = g.static_atoms;
    j["operators"] = g.operators;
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
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "; parse " << parse_s << " s, grounding " << ground_s << " s: " << g.fluent_atoms
              << " atoms (" << g.static_atoms << " static compiled away), " << g.operators
              << " operators, " << g.relaxed_iterations << " relaxed-reachability passes\n";
    for (int op : result.plan)
      if (!isAuxiliaryOperator(task->op(op).name)) std::cout << task->op(op).name << "\n";
    std::cout << "; search " << planner << ": " << toString(result.status) << " in " << s.seconds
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
    if (result.status == SearchStatus::kSolved)
      std::cout << "; cost = " << result.cost
                << (task->unitCost() ? " (unit cost)" : " (general cost)") << ", plan length "
                << std::count_if(result.plan.begin(), result.plan.end(),
                                 [&](int op) { return !isAuxiliaryOperator(task->op(op).name); })
                << ", validated\n";
  }
  switch (result.status) {
    case SearchStatus::kSolved:
      return kExitOk;
    case SearchStatus::kUnsolvable:
      std::cerr << "tamp plan: " << options.problem_file << ": the problem is unsolvable\n";
      return kExitUnsolved;
    case SearchStatus::kTimeout:
      std::cerr << "tamp plan: time limit of " << options.time_limit_s << " s reached\n";
      return kExitLimit;
    case SearchStatus::kMemoryLimit:
      std::cerr << "tamp plan: memory limit of " << options.memory_limit << " reached\n";
      return kExitLimit;
  }
  return kExitInternalError;
}

int runPddlWrite(const PddlWriteOptions& options) {
  namespace fs = std::filesystem;
  using namespace tamp::pddl;
  try {
    const std::string encoding = options.encoding.empty()
                                     ? domains::pddl_writers::encodingNames(options.domain).front()
                                     : options.encoding;
    const std::string source = std::string(TAMP_DOMAINS_DIR) + "/" +
                               domains::pddl_writers::domainFile(options.domain, encoding);
    const std::string problem =
        domains::pddl_writers::writeProblem(options.domain, encoding, options.size, options.seed);
    const std::string domain_text = readTextFile(source);
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    const std::string stem = options.out_dir + "/" + options.domain + "-" + encoding;
    const std::string domain_out = stem + "-domain.pddl";
    const std::string problem_out =
        stem + "-" + std::to_string(options.size) + "-" + std::to_string(options.seed) + ".pddl";
    for (const auto& [path, text] :
         {std::pair{domain_out, domain_text}, std::pair{problem_out, problem}}) {
      std::ofstream out(path);
      out << text;
      if (!out) {
        std::cerr << path << ":1:1: cannot write the file\n";
        return kExitBadInput;
      }
    }
    std::cout << domain_out << "\n" << problem_out << "\n";
    return kExitOk;
  } catch (const PddlError& e) {
    std::cerr << "tamp pddl-write: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
