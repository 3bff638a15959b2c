// generate_problem: layout + QP solver + report of one spec.
#include "model/generate_problem.hpp"

#include <fstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include "model/layout_emitter.hpp"
#include "model/names_emitter.hpp"
#include "model/runtime_workspace.hpp"
#include "model/scp_structure.hpp"

namespace trajgen {

GenerateReport generate_problem(const Spec& spec, const std::filesystem::path& dir) {
  if (spec.points < 1) throw InputError("points: must be at least 1");
  if (spec.obstacle_capacity < 0) throw InputError("obstacle_capacity: must not be negative");
  std::filesystem::create_directories(dir);
  const ScpStructure st = build_scp_structure(spec);
  EmitOptions options;
  options.max_iterations = spec.qp.max_iterations;
  options.tolerance = spec.qp.tolerance;
  options.names_header = "tg_names.h";  // the spec's C names (names_emitter.hpp)
  options.origin = "SCP subproblem of spec \"" + spec.name + "\" (docs/scp_subproblem.md)";
  GenerateReport r;
  r.factor = emit_qp_solver(st.pattern, options, dir);
  r.runtime_workspace_bytes = runtime_workspace_bytes(st, r.factor.workspace_bytes);
  emit_layout(spec, st, r.runtime_workspace_bytes, dir);
  emit_names(spec, r.runtime_workspace_bytes, dir);
  r.name = spec.name;
  r.points = spec.points;
  r.obstacle_capacity = spec.obstacle_capacity;
  r.obstacle_slots = spec.obstacle_slots;
  r.segment_slots = spec.segment_slots;
  r.n = st.pattern.n;
  r.p = st.pattern.p;
  r.m = st.pattern.m;
  r.p_nnz = st.pattern.P.nnz();
  r.a_nnz = st.pattern.A.nnz();
  r.g_nnz = st.pattern.G.nnz();

  nlohmann::ordered_json j;
  j["name"] = r.name;
  j["points"] = r.points;
  j["obstacle_capacity"] = r.obstacle_capacity;
  j["obstacle_slots"] = r.obstacle_slots;
  j["segment_slots"] = r.segment_slots;
  j["n"] = r.n;
  j["p"] = r.p;
  j["m"] = r.m;
  j["P_nnz"] = r.p_nnz;
  j["A_nnz"] = r.a_nnz;
  j["G_nnz"] = r.g_nnz;
  j["kkt_dim"] = r.factor.kkt_dim;
  j["kkt_form"] = r.factor.kkt_form;            // which Newton system is factored
  j["factor_dim"] = r.factor.factor_dim;        // its dimension
  j["eliminated_rows"] = r.factor.eliminated_rows;
  j["kkt_nnz"] = r.factor.kkt_nnz;              // of the factored matrix
  j["l_nnz"] = r.factor.l_nnz;
  j["factor_flops"] = r.factor.factor_flops;
  j["solve_flops"] = r.factor.solve_flops;
  j["workspace_bytes"] = r.factor.workspace_bytes;                  // the QP solver's
  j["runtime_workspace_bytes"] = r.runtime_workspace_bytes;          // all a flight caller provides
  // worst-case instructions of one IPM iteration / the fixed overhead of a QP
  // call, default settings (TG_QP_WCET_* of tg_qp.h)
  j["wcet_iteration_instr_m7"] = r.factor.wcet_iteration_m7;
  j["wcet_overhead_instr_m7"] = r.factor.wcet_overhead_m7;
  j["wcet_iteration_instr_host"] = r.factor.wcet_iteration_host;
  j["wcet_overhead_instr_host"] = r.factor.wcet_overhead_host;
  j["ordering"] = r.factor.ordering;
  std::ofstream out(dir / "report.json", std::ios::binary);
  out << j.dump(2) << "\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + (dir / "report.json").string());
  return r;
}

}  // namespace trajgen
