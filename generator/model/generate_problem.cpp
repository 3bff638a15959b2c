// generate_problem: layout + QP solver + report of one spec.
#include "model/generate_problem.hpp"

#include <nlohmann/json.hpp>
#include "emit/spec_folder.hpp"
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
  const EmitOptions options =
      spec_qp_options(spec.qp, "SCP subproblem of spec \"" + spec.name + "\" (docs/scp_subproblem.md)");
  GenerateReport r;
  static_cast<QpReport&>(r) = make_qp_report(st.pattern, emit_qp_solver(st.pattern, options, dir));
  r.runtime_workspace_bytes = runtime_workspace_bytes(st, r.factor.workspace_bytes);
  emit_layout(spec, st, r.runtime_workspace_bytes, dir);
  emit_names(spec, r.runtime_workspace_bytes, dir);
  r.name = spec.name;
  r.points = spec.points;
  r.obstacle_capacity = spec.obstacle_capacity;
  r.obstacle_slots = spec.obstacle_slots;
  r.segment_slots = spec.segment_slots;

  nlohmann::ordered_json j;
  j["name"] = r.name;
  j["points"] = r.points;
  j["obstacle_capacity"] = r.obstacle_capacity;
  j["obstacle_slots"] = r.obstacle_slots;
  j["segment_slots"] = r.segment_slots;
  report_qp_sizes(j, r);
  j["runtime_workspace_bytes"] = r.runtime_workspace_bytes;          // all a flight caller provides
  report_qp_wcet(j, r.factor);
  write_report(dir, j);
  return r;
}

}  // namespace trajgen
