#include "tamp/domains/pddl_writers/problem_writer.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "tamp/pddl/pddl_error.h"

namespace tamp::domains::pddl_writers {

using pddl::PddlError;

namespace {

const std::map<std::string, std::vector<std::string>>& catalogue() {
  static const std::map<std::string, std::vector<std::string>> c = {
      {"clutter", {"conditional", "counts", "chain"}},
      {"hanoi", {"arms", "classic"}},
      {"kitchen", {"strips"}},
      {"multi_clutter", {"conditional"}}};
  return c;
}

std::string obj(int i) {
  return sceneObjectName(i);
}
std::string num(int n) {
  return "n" + std::to_string(n);
}

/// Number objects n1..nK (n0 is a domain constant) and the (next n(k) n(k-1)) chain.
void writeNumbers(std::ostringstream& objects, std::ostringstream& init, int max_count) {
  for (int n = 1; n <= max_count; ++n) {
    objects << " " << num(n);
    init << " (next " << num(n) << " " << num(n - 1) << ")";
  }
  if (max_count > 0) objects << " - num";
}

int holderOf(const ClutterScene& s, int object) {
  for (std::size_t a = 0; a < s.held.size(); ++a)
    if (s.held[a] == object) return static_cast<int>(a);
  return -1;
}

/// (free agent) for every agent that holds nothing.
void writeFreeAgents(std::ostringstream& init, const ClutterScene& s, const char* const* agents,
                     std::size_t count) {
  init << "\n   ";
  for (std::size_t a = 0; a < count; ++a)
    if (a >= s.held.size() || s.held[a] < 0) init << " (free " << agents[a] << ")";
}

void writeObjectFacts(std::ostringstream& init, const ClutterScene& s, const char* const* agents) {
  const std::vector<std::vector<bool>> reach = s.usableReach();
  for (int i = 0; i < s.objects; ++i) {
    const int holder = holderOf(s, i);
    // A held object blocks nothing any more: the caller leaves it out of `blocks`.
    if (holder >= 0)
      init << "\n    (holding " << agents[holder] << " " << obj(i) << ")";
    else
      init << "\n    (on-table " << obj(i) << ")";
    init << " (" << (s.large[i] ? "large " : "small ") << obj(i) << ")";
    for (std::size_t a = 0; a < reach.size(); ++a)
      if (reach[a][i]) init << " (reach " << agents[a] << " " << obj(i) << ")";
  }
}

}  // namespace

std::string sceneObjectName(int k) {
  return "o" + std::to_string(k + 1);
}

const char* clutterArmName(int agent) {
  return agent == 0 ? "left" : "right";
}

const std::vector<std::string>& encodingNames(const std::string& domain) {
  const auto it = catalogue().find(domain);
  if (it == catalogue().end())
    throw PddlError("unknown domain '" + domain +
                    "'; expected clutter, hanoi, kitchen or multi_clutter");
  return it->second;
}

std::string domainFile(const std::string& domain, const std::string& encoding) {
  const auto& names = encodingNames(domain);
  if (std::find(names.begin(), names.end(), encoding) == names.end()) {
    std::string expected;
    for (const auto& n : names) expected += (expected.empty() ? "" : ", ") + n;
    throw PddlError("unknown encoding '" + encoding + "' of " + domain + "; expected " + expected);
  }
  if (domain == "clutter") return "clutter/pddl/clutter-" + encoding + ".pddl";
  if (domain == "hanoi") return "hanoi/pddl/hanoi-" + encoding + ".pddl";
  if (domain == "kitchen") return "kitchen/pddl/kitchen.pddl";
  return "multi_clutter/pddl/multi-clutter.pddl";
}

std::string writeClutterProblem(const ClutterScene& s, const std::string& encoding) {
  if (encoding != "conditional" && encoding != "counts" && encoding != "chain")
    throw PddlError("unknown encoding '" + encoding +
                    "' of clutter; expected conditional, counts, chain");
  const std::vector<int> counts = s.blockerCounts(0);
  const int max_count = s.objects ? *std::max_element(counts.begin(), counts.end()) : 0;
  std::ostringstream objects, init;
  for (int i = 0; i < s.objects; ++i) objects << " " << obj(i);
  objects << " - obj";
  writeNumbers(objects, init, max_count);
  static const char* const kArms[] = {clutterArmName(0), clutterArmName(1)};
  writeFreeAgents(init, s, kArms, 2);
  writeObjectFacts(init, s, kArms);
  if (encoding == "chain") {
    // Blockers are numbered per object in the order of `blocks` (nearest the robot first
    // is not required: any order gives the same plans, checks cost nothing).
    std::vector<int> seen(s.objects, 0);
    for (const auto& [b, o] : s.blocks[0])
      init << "\n    (nth-blocker " << obj(o) << " " << num(counts[o] - seen[o]++) << " " << obj(b)
           << ")";
  } else {
    const char* relation = encoding == "counts" ? "blocking" : "blocks";
    for (const auto& [b, o] : s.blocks[0])
      init << "\n    (" << relation << " " << obj(b) << " " << obj(o) << ")";
  }
  for (int i = 0; i < s.objects; ++i)
    init << "\n    (blocker-count " << obj(i) << " " << num(counts[i]) << ")";
  std::ostringstream out;
  out << "; clutter, " << s.objects << " objects, " << s.blocks[0].size()
      << " blocking pairs, target " << obj(s.targets.at(0)) << " with " << counts[s.targets[0]]
      << " direct blockers\n"
      << "(define (problem clutter-" << encoding << "-" << s.objects << ")\n  (:domain clutter-"
      << encoding << ")\n  (:objects" << objects.str() << ")\n  (:init" << init.str()
      << ")\n  (:goal (grasped " << obj(s.targets[0]) << "))\n  (:metric minimize (total-cost)))\n";
  return out.str();
}

std::string writeMultiClutterProblem(const ClutterScene& s) {
  std::vector<int> c0 = s.blockerCounts(0), c1 = s.blockerCounts(1);
  int max_count = 0;
  for (int i = 0; i < s.objects; ++i) max_count = std::max({max_count, c0[i], c1[i]});
  std::ostringstream objects, init;
  objects << " robot1 robot2 - robot";
  for (int i = 0; i < s.objects; ++i) objects << " " << obj(i);
  objects << " - obj";
  writeNumbers(objects, init, max_count);
  static const char* const kRobots[] = {"robot1", "robot2"};
  writeFreeAgents(init, s, kRobots, 2);
  writeObjectFacts(init, s, kRobots);
  for (int v = 0; v < 2; ++v) {
    if (v < static_cast<int>(s.place_blocked.size()) && s.place_blocked[v])
      init << "\n    (place-blocked " << kRobots[v] << ")";
    for (const auto& [b, o] : s.blocks[v])
      init << "\n    (blocks " << kRobots[v] << " " << obj(b) << " " << obj(o) << ")";
    const auto& c = v == 0 ? c0 : c1;
    for (int i = 0; i < s.objects; ++i)
      init << "\n    (blocker-count " << kRobots[v] << " " << obj(i) << " " << num(c[i]) << ")";
  }
  std::ostringstream out;
  out << "; multi_clutter, " << s.objects << " objects, " << s.targets.size() << " targets\n"
      << "(define (problem multi-clutter-" << s.objects
      << ")\n  (:domain multi-clutter)\n  (:objects" << objects.str() << ")\n  (:init" << init.str()
      << ")\n  (:goal (and";
  for (int t : s.targets) out << " (grasped " << obj(t) << ")";
  out << "))\n  (:metric minimize (total-cost)))\n";
  return out.str();
}

std::string writeHanoiProblem(int discs, const std::string& encoding) {
  auto d = [](int i) { return "d" + std::to_string(i); };
  std::ostringstream out;
  if (encoding == "classic") {
    out << "(define (problem hanoi-classic-" << discs
        << ") (:domain hanoi)\n  (:objects peg1 peg2 peg3";
    for (int i = 1; i <= discs; ++i) out << " " << d(i);
    out << ")\n  (:init (clear peg2) (clear peg3) (clear d1)";
    for (int i = 1; i <= discs; ++i) {
      out << "\n    (smaller peg1 " << d(i) << ") (smaller peg2 " << d(i) << ") (smaller peg3 "
          << d(i) << ")";
      for (int j = i + 1; j <= discs; ++j) out << " (smaller " << d(j) << " " << d(i) << ")";
    }
    for (int i = 1; i < discs; ++i) out << "\n    (on " << d(i) << " " << d(i + 1) << ")";
    out << " (on " << d(discs) << " peg1))\n  (:goal (and";
    for (int i = 1; i < discs; ++i) out << " (on " << d(i) << " " << d(i + 1) << ")";
    out << " (on " << d(discs) << " peg3))))\n";
    return out.str();
  }
  if (encoding != "arms")
    throw PddlError("unknown encoding '" + encoding + "' of hanoi; expected arms, classic");
  HanoiPicture start;
  start.discs = discs;
  for (int k = discs - 1; k >= 0; --k) start.rods[0].push_back(k);
  return writeHanoiArmsProblem(start);
}

std::string writeHanoiArmsProblem(const HanoiPicture& p) {
  auto d = [](int size) { return "d" + std::to_string(size + 1); };
  auto base = [](int rod) { return "base" + std::to_string(rod + 1); };
  auto rod = [](int r) { return "rod" + std::to_string(r + 1); };
  const char* arms[2] = {"left", "right"};
  std::ostringstream out;
  out << "; Tower of Hanoi with two arms: reach and blocking from the scene's geometry.\n"
      << "(define (problem hanoi-arms-" << p.discs << ") (:domain hanoi-arms)\n"
      << "  (:objects rod1 rod2 rod3 - rod base1 base2 base3 - base";
  for (int i = 0; i < p.discs; ++i) out << " " << d(i);
  out << " - disc)\n  (:init";
  for (int a = 0; a < 2; ++a)
    if (p.holding_arm != a) out << " (free " << arms[a] << ")";
  if (p.held >= 0) out << " (holding " << arms[p.holding_arm] << " " << d(p.held) << ")";
  out << "\n   ";
  for (int a = 0; a < 2; ++a)
    for (int r = 0; r < 3; ++r)
      if (p.reach[a][r]) out << " (reach " << arms[a] << " " << rod(r) << ")";
  for (int a = 0; a < 2; ++a)
    for (int r = 0; r < 3; ++r)
      if (p.blocked[a][r]) out << " (blocked " << arms[a] << " " << rod(r) << ")";
  for (const auto& [a, disc, r] : p.no_place)
    out << " (no-place " << arms[a] << " " << d(disc) << " " << rod(r) << ")";
  if (!p.no_place.empty()) {
    // Only needed with (no-place ...): where a place of each disc is a put-back.
    for (int r = 0; r < 3; ++r)
      for (int disc : p.rods[static_cast<std::size_t>(r)])
        out << " (origin " << d(disc) << " " << rod(r) << ")";
    if (p.held >= 0) out << " (origin " << d(p.held) << " " << rod(p.held_from) << ")";
  }
  out << "\n   ";
  for (int r = 0; r < 3; ++r) out << " (in-rod " << base(r) << " " << rod(r) << ")";
  for (int r = 0; r < 3; ++r) {
    const auto& stack = p.rods[static_cast<std::size_t>(r)];
    std::string below = base(r);
    for (int disc : stack) {
      out << "\n    (on " << d(disc) << " " << below << ") (in-rod " << d(disc) << " " << rod(r)
          << ")";
      below = d(disc);
    }
    out << " (clear " << below << ")";
  }
  for (int i = 0; i < p.discs; ++i) {
    out << "\n    (smaller base1 " << d(i) << ") (smaller base2 " << d(i) << ") (smaller base3 "
        << d(i) << ")";
    for (int j = i + 1; j < p.discs; ++j) out << " (smaller " << d(j) << " " << d(i) << ")";
  }
  out << ")\n  (:goal (and";
  for (int i = 0; i + 1 < p.discs; ++i) out << " (on " << d(i) << " " << d(i + 1) << ")";
  if (p.discs > 0) out << " (on " << d(p.discs - 1) << " " << base(p.goal_rod) << ")";
  out << "))\n  (:metric minimize (total-cost)))\n";
  return out.str();
}

}  // namespace tamp::domains::pddl_writers
