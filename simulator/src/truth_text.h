#pragma once
// Internal: the text files of truth/ (README, traversal.json).
#include <string>
#include <vector>

#include "steadymap/simulator/traversal.h"

namespace steadymap::sim::detail {

std::string truth_readme();
std::string traversal_json(const Traversal& trav, const SimulationConfig& config, const std::vector<std::size_t>& points);

}  // namespace steadymap::sim::detail
