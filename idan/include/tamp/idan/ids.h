#pragma once

#include <cstdint>
#include <limits>

namespace tamp::idan {

/// Index of a node in an AndOrGraph.
using NodeId = std::uint32_t;
/// Index of a hyper-arc in an AndOrGraph.
using ArcId = std::uint32_t;
/// Opaque id of a workspace configuration, issued by the knowledge base (the paper's `nc`).
using ConfigurationId = std::uint64_t;

inline constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();

}  // namespace tamp::idan
