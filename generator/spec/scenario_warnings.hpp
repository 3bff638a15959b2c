// Facts about a valid scenario that do not make it invalid but that a user
// should hear before flying its answer (docs/scp_subproblem.md, "Paths of
// any length").
#pragma once
#include <string>
#include <vector>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// One line per finding, "" free; empty when there is nothing to say. Today:
// the straight path's segments, |goal - start| / (N + 1), are longer than
// twice an obstacle's smallest semi-axis, so the path can only pass that
// obstacle with a detour of whole straight segments (more points help).
std::vector<std::string> scenario_warnings(const Scenario& scenario, const Spec& spec);

}  // namespace trajgen
