// Reader of QPS files (MPS with a QUADOBJ section), as in the Maros-Meszaros
// set: ROWS (N/E/L/G), COLUMNS, RHS (objective constant c0 = -RHS of the
// objective row), RANGES, BOUNDS (UP/LO/FX/FR/MI/PL), QUADOBJ (one triangle).
// Converted to  min 1/2 x'Px + q'x + c0  s.t.  Ax = b, Gx <= h: ranged and
// bounded rows become one or two G rows (constraint rows first, then
// bounds), infinite bounds (|value| >= 1e20) are dropped, fixed bounds and
// equal-range rows become A rows.
#pragma once
#include <istream>
#include <string>
#include "qp/qp_problem.hpp"

namespace trajgen {

// Throws InputError "<source>:<line>: <reason>".
QpInstance read_qps(std::istream& in, const std::string& source_name);
QpInstance read_qps_file(const std::string& path);

}  // namespace trajgen
