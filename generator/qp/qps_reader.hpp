// Reader of QPS files (MPS with a quadratic section), as in the
// Maros-Meszaros set, free or fixed layout (names with blanks): ROWS (N/E/L/G),
// COLUMNS, RHS (objective constant c0 = -RHS of the objective row), RANGES,
// BOUNDS (UP/LO/FX/FR/MI/PL), QUADOBJ or HESSIAN (one triangle, each entry
// once), QMATRIX or QSECTION (the full matrix; P is its symmetric part).
// Converted to  min 1/2 x'Px + q'x + c0  s.t.  Ax = b, Gx <= h: ranged and
// bounded rows become one or two G rows (constraint rows first, then
// bounds), infinite bounds (|value| >= 1e20) are dropped, fixed bounds and
// equal-range rows become A rows. An infinity that can never hold (LO +inf,
// UP -inf, FX inf, an E row = inf, L <= -inf, G >= +inf) is refused.
#pragma once
#include <istream>
#include <string>
#include "qp/qp_problem.hpp"

namespace trajgen {

// Throws InputError "<source>:<line>: <reason>".
QpInstance read_qps(std::istream& in, const std::string& source_name);
QpInstance read_qps_file(const std::string& path);

}  // namespace trajgen
