// ocp_structure [SPEC.json] : the KKT forms the emitter can choose for the
// OCP's SCP subproblem (generator/ocp/ocp_structure.hpp; default
// problems/ocp_n30.json), one line each: the factored dimension, nnz(L),
// flops per factorisation and per solve, workspace bytes. docs/ocp.md, "The
// SCP subproblem", quotes its output.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include "ocp/ocp_structure.hpp"
#include "qp/qp_emitter.hpp"
#include "qp/qp_harness.hpp"

using namespace trajgen;

int main(int argc, char** argv) try {
  const std::string path = argc > 1 ? argv[1] : std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";
  const OcpSpec spec = load_ocp_spec(path);
  const ocp::OcpStructure s = ocp::build_ocp_structure(spec, ocp::lgl_grid(spec.nodes));
  const QpPattern& q = s.pattern;
  std::printf("%s: N %d, K %d: n %d p %d m %d, nnz P %d A %d G %d\n", spec.name.c_str(), spec.nodes, s.slots, q.n,
              q.p, q.m, q.P.nnz(), q.A.nnz(), q.G.nnz());
  const std::filesystem::path dir = make_temp_dir("trajgen-ocp-structure");
  struct Form {
    const char* name;
    KktForm form;
    int limit;
  };
  for (const Form f : {Form{"automatic", KktForm::automatic, 1 << 30}, Form{"full", KktForm::full, 1 << 30},
                       Form{"condensed, rows <= 1", KktForm::condensed, 1},
                       Form{"condensed, rows <= 4", KktForm::condensed, 4},
                       Form{"condensed, all rows", KktForm::condensed, 1 << 30}}) {
    EmitOptions o;
    o.kkt_form = f.form;
    o.condense_max_row_nnz = f.limit;
    const FactorReport r = emit_qp_solver(q, o, dir / "solver");
    std::printf("| %s | %s | %d | %d | %lld | %lld | %lld |\n", f.name, r.kkt_form.c_str(), r.factor_dim,
                static_cast<int>(r.l_nnz), static_cast<long long>(r.factor_flops),
                static_cast<long long>(r.solve_flops), static_cast<long long>(r.workspace_bytes));
  }
  std::filesystem::remove_all(dir);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ocp_structure: %s\n", e.what());
  return 2;
}
