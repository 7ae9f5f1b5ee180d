#pragma once
// Loading AND/OR graphs from files a person writes and reads.
//
// The YAML format (documented with an example in docs/graph_spec.md):
//   graph: <name>
//   root: <name of the augmented node, instantiated as NAME#i>     (optional)
//   nodes:          [{name, terminal: success|failure (optional), cost (optional, default 0)}]
//   augmented_arcs: [{name, parent, cost, actions}]                 (children = {root})
//   hyperarcs:      [{name, children: [..], parent, cost, actions}]
//   actions:        [{name, role, args: [..] (optional)}]
// Every error names file:line and what was expected: unknown node, duplicate name, no success
// terminal, a cycle, a success node unreachable from the root, negative cost, an action without
// an agent role, an unknown key, a value of the wrong type.
//
// The plain-text format of the group's earlier AND/OR graph software is imported unchanged (see
// importLegacyGraph). loadGraphSpec() picks the format from the extension.

#include <filesystem>
#include <memory>
#include <string>

#include "tamp/idan/and_or_graph.h"
#include "tamp/idan/graph_spec_error.h"

namespace tamp::idan {

/// `.yaml` / `.yml` files (any case) are read as YAML specs, anything else as the legacy text
/// format. Files are read with common::readTextFile (regular files only, size capped).
std::shared_ptr<const AndOrGraph> loadGraphSpec(const std::filesystem::path& path);

/// Reads a YAML graph spec. Throws GraphSpecError.
std::shared_ptr<const AndOrGraph> loadYamlGraphSpec(const std::filesystem::path& path);
/// Parses YAML spec text; `source` names it in errors.
std::shared_ptr<const AndOrGraph> parseYamlGraphSpec(const std::string& text,
                                                     const std::string& source);

/// Imports the legacy plain-text format: whitespace-separated tokens (line breaks carry no
/// meaning, no comments); header `graph_name node_count head_node` (the head is the success
/// node); node_count records `node_name cost`; then hyper-arc records
/// `arc_name child_count parent_name cost lower_graph child...` to the end of the file. The
/// fifth field is `-` or a graph file in the same folder (or below it, never outside) whose
/// cheapest solution cost replaces the arc's cost; lower graphs nest at most 32 files deep.
/// Nodes that are never a parent are start leaves. The format has no failure marker, so
/// imported graphs have none, and no root. A wrong node count, an unknown name or a
/// truncated record is an error with its line (the original software silently misparsed).
std::shared_ptr<const AndOrGraph> importLegacyGraph(const std::filesystem::path& path);
/// Parses legacy text; lower graphs are looked up in `folder`.
std::shared_ptr<const AndOrGraph> parseLegacyGraph(const std::string& text,
                                                   const std::string& source,
                                                   const std::filesystem::path& folder);

/// Cost of the cheapest solution of a freshly instantiated `graph` (start leaves achieved):
/// what a legacy lower graph contributes to the hyper-arc that names it.
double cheapestSolutionCost(const AndOrGraph& graph);

}  // namespace tamp::idan
