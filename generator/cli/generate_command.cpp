// trajgen generate SPEC -o DIR
#include <iostream>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "model/generate_problem.hpp"
#include "ocp/generate_ocp.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/output_file.hpp"
#include "spec/spec.hpp"

namespace trajgen {

namespace {
const char* kGenerateHelp =
    "usage: trajgen generate SPEC -o DIR\n"
    "\n"
    "Reads the problem spec SPEC (see docs/spec.md), builds the SCP subproblem's\n"
    "sparsity symbolically, and writes to DIR (replacing it as a whole, never half;\n"
    "DIR must be new, empty or hold only files generate writes, and not be a link).\n"
    "A geometric spec (the default kind):\n"
    "  tg_qp.h, tg_qp.c          the fixed-size interior-point QP solver (C99, + - * / only)\n"
    "  tg_layout.h, tg_layout.c  where every Jacobian and Hessian entry goes, and the spec's constants\n"
    "  tg_names.h                the spec's C names: tg_x of the sources is <name>_x in the objects\n"
    "  trajgen_solver.h          the public header: <NAME>_N, <NAME>_WORKSPACE_BYTES, <name>_solve_with, ...\n"
    "  report.json               sizes, nnz of the KKT factor, flops per factorisation\n"
    "An optimal-control spec (\"kind\": \"ocp_lgl\", docs/ocp.md), whose SCP loop is not\n"
    "written yet:\n"
    "  tg_qp.h, tg_qp.c                 the QP solver of the OCP's SCP subproblem\n"
    "  tg_ocp_layout.h, tg_ocp_layout.c where every entry goes, the LGL grid, the spec's constants\n"
    "  tg_names.h                       the spec's C names\n"
    "  trajgen_ocp_solver.h             the public header: <NAME>_NODES, <NAME>_QP_N, ...\n"
    "  report.json                      sizes, nnz of the KKT factor, flops per factorisation\n";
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
  const std::string& spec_path = a.positional[0];
  SpecKind kind = SpecKind::geometric;
  Spec spec;
  OcpSpec ocp_spec;
  try {
    kind = load_spec_kind(spec_path);
    if (kind == SpecKind::ocp_lgl)
      ocp_spec = load_ocp_spec(spec_path);
    else
      spec = load_spec(spec_path);
  } catch (const InputError& e) {
    err << "trajgen generate: " << e.what() << "\n";
    return 2;
  }
  // DIR is replaced as a whole, so it may only hold what generate writes
  // (for either kind: a folder may be regenerated from a spec of the other):
  // a mistaken -o (a source or home folder) is refused, not deleted.
  const auto own_entry = [](const std::string& name) {
    for (const char* ours : {"tg_qp.h", "tg_qp.c", "tg_layout.h", "tg_layout.c", "tg_names.h", "trajgen_solver.h", "report.json"})
      if (name == ours) return true;
    for (const std::string& ours : ocp::ocp_generated_files())
      if (name == ours) return true;
    return false;
  };
  OutputSet outputs;
  const std::filesystem::path staged = outputs.stage_directory(a.value("-o"), own_entry);
  if (kind == SpecKind::ocp_lgl) {
    const ocp::OcpGenerateReport report = ocp::generate_ocp(ocp_spec, staged);
    outputs.commit();
    out << ocp_spec.name << ": wrote " << a.value("-o") << " (optimal-control spec, " << report.nodes + 1
        << " LGL nodes)\n" << qp_summary(report);
    return 0;
  }
  const GenerateReport report = generate_problem(spec, staged);
  outputs.commit();
  out << spec.name << ": wrote " << a.value("-o") << "\n" << qp_summary(report);
  return 0;
}

}  // namespace trajgen
