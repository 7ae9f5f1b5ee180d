#pragma once
// Shared fixtures of the PDDL tests and benchmarks: loading the test domains, writing Tower of
// Hanoi problems of any size, and brute-force optimal costs h* over a whole reachable state space.
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "tamp/pddl/ast.h"
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/packed_state.h"

namespace tamp::pddl::testing {

struct LoadedTask {
  Domain domain;
  Problem problem;
  std::unique_ptr<GroundTask> task;
};

std::string dataPath(const std::string& file);
LoadedTask loadTask(const std::string& domain_file, const std::string& problem_file);
LoadedTask loadTaskFromText(const std::string& domain_text, const std::string& problem_text);
/// A testbed domain's PDDL encoding with the problem `tamp pddl-write` writes for size and seed.
LoadedTask loadWrittenTask(const std::string& domain, const std::string& encoding, int size,
                           std::uint64_t seed);

/// A task the parameterised suites name: `problem` is a file of tests/pddl/data (with `domain`),
/// "hanoi-N" (the classic Hanoi domain, N disks), or "<size>:<seed>" with domain
/// "writer:<domain>:<encoding>" (a problem written by pddl_writers).
struct NamedTask {
  std::string name;
  std::string domain;
  std::string problem;
};
void PrintTo(const NamedTask& task, std::ostream* os);
LoadedTask loadNamedTask(const NamedTask& task);

/// A ground task as text, one line per atom, operator (preconditions, effects and cost by atom
/// name), initial state and goal, in the task's order: two tasks are the same iff their listings
/// are, and the same up to order iff the listings are as sets.
std::vector<std::string> taskListing(const GroundTask& task);

/// The text of the IPC Hanoi domain in the test data.
std::string readHanoiDomain();

/// IPC-style Hanoi problem with n discs on peg1 to be moved to peg3.
std::string hanoiProblem(int discs);

/// Every reachable state (packed) with its optimal cost to the goal; h* < 0 means dead end.
struct StateSpace {
  int words = 0;
  std::vector<std::vector<PackedWord>> states;
  std::vector<long long> h_star;
};
StateSpace enumerateStateSpace(const GroundTask& task, int max_states = 200000);

}  // namespace tamp::pddl::testing
