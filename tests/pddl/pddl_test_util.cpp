#include "pddl_test_util.h"

#include <functional>
#include <map>
#include <queue>
#include <stdexcept>

#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/state_registry.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl::testing {

std::string dataPath(const std::string& file) {
  return std::string(TAMP_TEST_DATA_DIR) + "/" + file;
}

LoadedTask loadTask(const std::string& domain_file, const std::string& problem_file) {
  LoadedTask t;
  t.domain = parseDomainFile(dataPath(domain_file));
  t.problem = parseProblemFile(dataPath(problem_file), t.domain);
  t.task = std::make_unique<GroundTask>(ground(t.domain, t.problem));
  return t;
}

LoadedTask loadTaskFromText(const std::string& domain_text, const std::string& problem_text) {
  LoadedTask t;
  t.domain = parseDomain(domain_text, "domain.pddl");
  t.problem = parseProblem(problem_text, t.domain, "problem.pddl");
  t.task = std::make_unique<GroundTask>(ground(t.domain, t.problem));
  return t;
}

std::string readHanoiDomain() {
  return readTextFile(dataPath("hanoi-domain.pddl"));
}

std::string hanoiProblem(int discs) {
  std::string s = "(define (problem hanoi-" + std::to_string(discs) +
                  ") (:domain hanoi)\n (:objects peg1 peg2 peg3";
  for (int i = 1; i <= discs; ++i) s += " d" + std::to_string(i);
  s += ")\n (:init";
  for (int i = 1; i <= discs; ++i) {
    for (const char* peg : {"peg1", "peg2", "peg3"})
      s += " (smaller " + std::string(peg) + " d" + std::to_string(i) + ")";
    for (int j = i + 1; j <= discs; ++j)
      s += " (smaller d" + std::to_string(j) + " d" + std::to_string(i) + ")";
  }
  s += " (clear peg2) (clear peg3) (clear d1)";
  for (int i = 1; i < discs; ++i)
    s += " (on d" + std::to_string(i) + " d" + std::to_string(i + 1) + ")";
  s += " (on d" + std::to_string(discs) + " peg1))\n (:goal (and";
  for (int i = 1; i < discs; ++i)
    s += " (on d" + std::to_string(i) + " d" + std::to_string(i + 1) + ")";
  s += " (on d" + std::to_string(discs) + " peg3))))\n";
  return s;
}

StateSpace enumerateStateSpace(const GroundTask& task, int max_states) {
  StateRegistry registry(task);
  SuccessorGenerator successors(task);
  // Forward breadth-first enumeration; edges kept in reverse for the backward Dijkstra.
  std::vector<std::vector<std::pair<int, int>>> reverse_edges;  // child -> (parent, cost)
  std::queue<int> queue;
  std::vector<PackedWord> parent(registry.wordsPerState()), child(registry.wordsPerState());
  queue.push(registry.insertInitial(parent.data()));
  reverse_edges.emplace_back();
  std::vector<int> applicable;
  while (!queue.empty()) {
    const int id = queue.front();
    queue.pop();
    registry.unpack(id, parent.data());
    successors.applicable(parent.data(), applicable);
    for (int op : applicable) {
      successors.apply(op, parent.data(), child.data());
      const auto [cid, is_new] = registry.insert(child.data());
      if (is_new) {
        if (registry.size() > max_states)
          throw std::runtime_error("state space too large for a test");
        reverse_edges.emplace_back();
        queue.push(cid);
      }
      reverse_edges[cid].push_back({id, task.op(op).cost});
    }
  }
  StateSpace space;
  space.words = registry.wordsPerState();
  space.h_star.assign(registry.size(), -1);
  using Entry = std::pair<long long, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (int id = 0; id < registry.size(); ++id) {
    space.states.push_back(registry.unpacked(id));
    if (successors.isGoal(space.states.back().data())) {
      space.h_star[id] = 0;
      open.push({0, id});
    }
  }
  while (!open.empty()) {
    const auto [d, id] = open.top();
    open.pop();
    if (d > space.h_star[id]) continue;
    for (const auto& [pred, c] : reverse_edges[id])
      if (space.h_star[pred] < 0 || d + c < space.h_star[pred]) {
        space.h_star[pred] = d + c;
        open.push({d + c, pred});
      }
  }
  return space;
}

std::vector<std::string> taskListing(const GroundTask& task) {
  auto atoms = [&](const std::vector<int>& ids) {
    std::string s;
    for (int a : ids) s += " " + task.atomName(a);
    return s;
  };
  std::vector<std::string> lines;
  for (int a = 0; a < task.numAtoms(); ++a) lines.push_back("atom " + task.atomName(a));
  for (const Operator& o : task.operators()) {
    std::string s = o.name + " schema " + task.schemaName(o.schema) + " args";
    for (int arg : o.args) s += " " + task.objectName(arg);
    s += " cost " + std::to_string(o.cost) + " pre" + atoms(o.precondition) + " not" +
         atoms(o.negative_precondition) + " add" + atoms(o.add) + " del" + atoms(o.del);
    for (const ConditionalEffect& e : o.conditional)
      s += " when" + atoms(e.condition) + " not" + atoms(e.negative_condition) +
           (e.is_add ? " add " : " del ") + task.atomName(e.atom);
    lines.push_back(s);
  }
  lines.push_back("init" + atoms(task.initial()));
  lines.push_back("goal" + atoms(task.goal()) + " not" + atoms(task.negativeGoal()) +
                  (task.goalReachable() ? "" : " unreachable"));
  return lines;
}

void PrintTo(const NamedTask& task, std::ostream* os) {
  *os << task.name;
}

LoadedTask loadWrittenTask(const std::string& domain, const std::string& encoding, int size,
                           std::uint64_t seed) {
  return loadTaskFromText(readTextFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                                       domains::pddl_writers::domainFile(domain, encoding)),
                          domains::writePddlProblem({domain, encoding, size, seed}));
}

LoadedTask loadNamedTask(const NamedTask& c) {
  if (c.domain.rfind("writer:", 0) == 0) {
    const auto colon = c.domain.find(':', 7);
    const std::string domain = c.domain.substr(7, colon - 7), encoding = c.domain.substr(colon + 1);
    const auto sep = c.problem.find(':');
    return loadWrittenTask(domain, encoding, std::stoi(c.problem.substr(0, sep)),
                           std::stoull(c.problem.substr(sep + 1)));
  }
  if (c.problem.rfind("hanoi-", 0) == 0)
    return loadTaskFromText(readHanoiDomain(), hanoiProblem(std::stoi(c.problem.substr(6))));
  return loadTask(c.domain, c.problem);
}

}  // namespace tamp::pddl::testing
