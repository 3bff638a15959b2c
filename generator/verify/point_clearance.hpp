// Clearance at a plan's points (Eq. 21 / Eq. 5 at the nodes): h_j(P_i, t_i)
// against obstacle j's clearance level at each point's own time, recorded as
// the check "clearance". Shared by the geometric and the OCP verifier.
#pragma once
#include <array>
#include <vector>
#include "spec/scenario.hpp"
#include "verify/check_ledger.hpp"

namespace trajgen {

struct ClosestApproach {
  double margin = 0;  // min over the points and obstacles of h - level (0 without obstacles)
  int point = -1, obstacle = -1;
};

// Points first ... last of `positions` at `times`; `point_prefix` names a
// point in the messages ("P_" -> "P_3", "node " -> "node 3"), `level_name`
// the level ("eps_s", "level").
ClosestApproach check_point_clearance(const Scenario& sc, const std::vector<std::array<double, 3>>& positions,
                                      const std::vector<double>& times, int first, int last, double clearance,
                                      double standoff, double tolerance, const char* point_prefix,
                                      const char* level_name, Ledger& ledger);

}  // namespace trajgen
