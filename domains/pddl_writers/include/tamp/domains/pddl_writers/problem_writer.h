#pragma once
// Problem writers of the PDDL encodings of the testbed's four domains (domain knowledge, so they
// live in domains/, not in the domain-independent baseline_pddl/). The domain files are real
// files under domains/<domain>/pddl/ (see domains/README.md); the writers produce problems from
// sizes and a seed (or from a ClutterScene) so that any external planner can run on the very same
// encodings. Problems by domain name, size and seed: tamp/domains/pddl_problem.h (`tamp
// pddl-write`), which generates clutter instances with the clutter domain's one generator.
#include <string>
#include <vector>

#include "tamp/domains/pddl_writers/clutter_scene.h"

namespace tamp::domains::pddl_writers {

/// Encodings of a domain, the default first; throws PddlError for an unknown domain.
const std::vector<std::string>& encodingNames(const std::string& domain);

/// The domain file of an encoding, relative to the domains/ directory, e.g.
/// "clutter/pddl/clutter-counts.pddl". Throws PddlError for an unknown domain or encoding.
std::string domainFile(const std::string& domain, const std::string& encoding);

/// The PDDL name of object `k` (0-based) of a ClutterScene in the problems written from it
/// (clutter, multi_clutter): "o1", "o2", ...
std::string sceneObjectName(int k);
/// The PDDL name of clutter agent `agent` (ClutterScene::reach's index): "left", "right" (the
/// encodings' constants).
const char* clutterArmName(int agent);

/// encoding: "conditional", "counts" or "chain".
std::string writeClutterProblem(const ClutterScene& scene, const std::string& encoding);
std::string writeMultiClutterProblem(const ClutterScene& scene);
/// encoding: "arms" (two arms, hand-overs) or "classic" (IPC).
std::string writeHanoiProblem(int discs, const std::string& encoding);
/// `servings` cabbage + glass pairs; the seed decides which cabbages a radish blocks (at least
/// one).
std::string writeKitchenProblem(int servings, unsigned seed);

}  // namespace tamp::domains::pddl_writers
