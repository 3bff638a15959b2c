// Synthetic QPs with the structure of the SCP subproblem (banded Hessian
// over points, 4-nonzero clearance rows, rows coupling neighbouring points,
// many singleton bound rows) and a KNOWN optimum: x*, y*, z* and the active
// set are drawn first, then q, b, h are chosen so that the KKT conditions
// hold at them. Used by the tests and for measuring the emitted solver.
#pragma once
#include <cstdint>
#include <vector>
#include "qp/qp_problem.hpp"

namespace trajgen {

struct ScpLikeSize {
  int points = 30;         // 4 unknowns per point
  int obstacles = 20;      // one 4-nonzero row (x, y, z, slack) per point and obstacle
  int coupling_rows = 310; // rows over 3 neighbouring points (12 nonzeros + slack)
  int slacks = 91;         // elastic slacks (each >= 0: a singleton row)
  int bound_rows = 240;    // further singleton rows (state bounds)
  int equalities = 0;      // rows of A over neighbouring points
};

QpPattern scp_like_pattern(const ScpLikeSize& size);

struct KnownOptimumQp {
  QpInstance qp;
  std::vector<double> x, y, z;  // the optimum and multipliers it was built from
  double objective = 0.0;
};

// badly_scaled: Hessian entries spread over 1e-3..1e4 and penalty weights
// ~1e3 on the slacks, like the SCP subproblems.
KnownOptimumQp make_known_optimum_qp(const QpPattern& pattern, std::uint64_t seed, bool badly_scaled);

}  // namespace trajgen
