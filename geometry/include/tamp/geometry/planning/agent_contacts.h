#pragma once
// Contacts between two agents of one robot model (two arms, or two robots of a team:
// robot_library.h's loadRobotTeam): what a world that moves one agent at a time checks after
// every motion, so that no motion of one ever touched the other.

#include <string>
#include <utility>
#include <vector>

#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {

/// The pairs in contact at the context's state between what `a` and what `b` are made of: their
/// links (agentLinks) and the objects each holds. Empty when they are clear of each other.
std::vector<std::pair<std::string, std::string>> agentContacts(const PlanningContext& context,
                                                               const Agent& a, const Agent& b);

}  // namespace tamp::geometry
