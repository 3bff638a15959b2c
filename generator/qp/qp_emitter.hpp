// Emission of the fixed-pattern interior-point QP solver (tg_qp.h / tg_qp.c).
#pragma once
#include <filesystem>
#include <string>
#include "qp/qp_problem.hpp"

namespace trajgen {

struct EmitOptions {
  std::string prefix = "tg_qp";    // every exported C name starts with it
  int max_iterations = 40;         // default of the settings struct
  double tolerance = 1e-9;         // default relative tolerance
  std::string origin;              // one line naming what the code was made from
};

// What the symbolic analysis found; written to report.json by `generate`.
struct FactorReport {
  int kkt_dim = 0;
  long long kkt_nnz = 0;       // upper triangle incl. diagonal
  long long l_nnz = 0;         // strictly lower factor entries
  long long factor_flops = 0;  // multiply-adds + divisions per factorisation
  long long solve_flops = 0;   // per triangular solve pair
  long long workspace_bytes = 0;  // sizeof(workspace), computed from the arrays
  std::string ordering;        // e.g. "amd"
};

// Builds KKT structure, ordering and symbolic factor for the pattern and
// writes <dir>/tg_qp.h and <dir>/tg_qp.c (names from options.prefix).
// Same pattern and options: same bytes.
FactorReport emit_qp_solver(const QpPattern& pattern, const EmitOptions& options,
                            const std::filesystem::path& dir);

}  // namespace trajgen
