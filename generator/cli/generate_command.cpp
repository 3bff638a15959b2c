// trajgen generate SPEC -o DIR
#include <iostream>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "model/generate_problem.hpp"
#include "spec/output_file.hpp"
#include "spec/spec.hpp"

namespace trajgen {

namespace {
const char* kGenerateHelp =
    "usage: trajgen generate SPEC -o DIR\n"
    "\n"
    "Reads the problem spec SPEC (see docs/spec.md), builds the SCP subproblem's\n"
    "sparsity symbolically, and writes to DIR (replacing it as a whole, never half;\n"
    "DIR must be new, empty or hold only these files, and not be a link):\n"
    "  tg_qp.h, tg_qp.c          the fixed-size interior-point QP solver (C99, + - * / only)\n"
    "  tg_layout.h, tg_layout.c  where every Jacobian and Hessian entry goes, and the spec's constants\n"
    "  tg_names.h                the spec's C names: tg_x of the sources is <name>_x in the objects\n"
    "  trajgen_solver.h          the public header: <NAME>_N, <NAME>_WORKSPACE_BYTES, <name>_solve_with, ...\n"
    "  report.json               sizes, nnz of the KKT factor, flops per factorisation\n";
}  // namespace

int run_generate_command(const Args& args, std::ostream& out, std::ostream& err) {
  const ParsedArgs a = parse_args(args, {"-o"}, {"--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    out << kGenerateHelp;
    return 0;
  }
  if (a.positional.size() != 1 || !a.has("-o")) {
    err << "trajgen generate: expected SPEC and -o DIR (try trajgen generate --help)\n";
    return 2;
  }
  Spec spec;
  try {
    spec = load_spec(a.positional[0]);
  } catch (const InputError& e) {
    err << "trajgen generate: " << e.what() << "\n";
    return 2;
  }
  // DIR is replaced as a whole, so it may only hold what generate writes:
  // a mistaken -o (a source or home folder) is refused, not deleted.
  const auto own_entry = [](const std::string& name) {
    for (const char* ours : {"tg_qp.h", "tg_qp.c", "tg_layout.h", "tg_layout.c", "tg_names.h", "trajgen_solver.h", "report.json"})
      if (name == ours) return true;
    return false;
  };
  OutputSet outputs;
  const GenerateReport report = generate_problem(spec, outputs.stage_directory(a.value("-o"), own_entry));
  outputs.commit();
  out << fmt::format(
      "{}: wrote {}\n  QP: n {} p {} m {} (nnz P {} A {} G {}); KKT dim {}, factored {} form of "
      "dim {}, nnz(L) {}, {} flops per factorisation, {} per solve; workspace {} bytes; ordering {}\n",
      spec.name, a.value("-o"), report.n, report.p, report.m, report.p_nnz, report.a_nnz, report.g_nnz,
      report.factor.kkt_dim, report.factor.kkt_form, report.factor.factor_dim, report.factor.l_nnz,
      report.factor.factor_flops, report.factor.solve_flops, report.factor.workspace_bytes,
      report.factor.ordering);
  return 0;
}

}  // namespace trajgen
