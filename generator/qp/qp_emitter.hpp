// Emission of the fixed-pattern interior-point QP solver (tg_qp.h / tg_qp.c).
#pragma once
#include <filesystem>
#include <string>
#include "qp/qp_problem.hpp"

namespace trajgen {

// Which KKT system the emitted solver factors (docs/qp_solver.md):
// full: the quasi-definite system of dimension n + p + m; condensed: the
// rows of G with at most condense_max_row_nnz entries eliminated (all rows
// by default: dimension n + p, H = P + G'WG assembled every iteration);
// automatic: of full and condensed with every possible row limit, the one
// with the fewest modelled instructions per IPM iteration (near-ties: the
// smaller memory footprint, measured as the workspace of the layout the rule
// was calibrated with; qp_emitter.cpp, tie_break_footprint).
enum class KktForm { automatic, full, condensed };

struct EmitOptions {
  std::string prefix = "tg_qp";    // every exported C name starts with it
  int max_iterations = 100;        // default of the settings struct (specs set their own)
  double tolerance = 1e-9;         // default relative tolerance
  std::string origin;              // one line naming what the code was made from
  std::string names_header;        // non-empty: tg_qp.h includes it first (a spec's tg_names.h)
  KktForm kkt_form = KktForm::automatic;
  int condense_max_row_nnz = 1 << 30;  // condensed only: rows with more entries stay in the KKT
};

// What the symbolic analysis found; written to report.json by `generate`.
struct FactorReport {
  int kkt_dim = 0;             // n + p + m
  long long kkt_nnz = 0;       // upper triangle incl. diagonal of the factored matrix
  long long l_nnz = 0;         // strictly lower factor entries
  long long factor_flops = 0;  // multiply-adds + divisions per factorisation (+ assembly)
  long long solve_flops = 0;   // per solve of the full KKT system (incl. G products if condensed)
  long long workspace_bytes = 0;  // sizeof(workspace), computed from the arrays
  std::string ordering;        // e.g. "amd"
  std::string kkt_form;        // "full" or "condensed": the form emitted
  int eliminated_rows = 0;     // condensed: rows of G eliminated
  int eliminated_max_row_nnz = 0;  // condensed: the row limit used
  int factor_dim = 0;          // dimension of the factored matrix
  long long assembly_flops = 0;  // condensed: G'WG per iteration (in factor_flops too)
  // Models of the work per IPM iteration for both forms (condensed: the best
  // row limit; 0 when not analysed): flops (one factorisation, ~2.5 solves
  // with their KKT products) and instructions (calibrated by callgrind). The
  // automatic choice takes the fewest instructions, near-ties (5 %) going to
  // the smaller footprint (tie_break_footprint in qp_emitter.cpp).
  long long full_iteration_flops = 0, condensed_iteration_flops = 0;
  long long full_iteration_instructions = 0, condensed_iteration_instructions = 0;
  // Worst-case instructions per IPM iteration and fixed overhead per call,
  // default settings (TG_QP_WCET_* of tg_qp.h; qp/wcet_model.hpp).
  long long wcet_iteration_m7 = 0, wcet_overhead_m7 = 0, wcet_iteration_host = 0, wcet_overhead_host = 0;
};

// Builds KKT structure, ordering and symbolic factor for the pattern and
// writes <dir>/tg_qp.h and <dir>/tg_qp.c (names from options.prefix).
// Same pattern and options: same bytes.
FactorReport emit_qp_solver(const QpPattern& pattern, const EmitOptions& options,
                            const std::filesystem::path& dir);

}  // namespace trajgen
