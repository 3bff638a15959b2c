#include "verify/ocp_report_format.hpp"

#include <cmath>
#include <fmt/format.h>

#include "verify/report_format.hpp"

namespace trajgen {

namespace {
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
}  // namespace

std::string format_ocp_report_text(const OcpVerifyReport& r) {
  std::string out;
  out += fmt::format("OCP trajectory ({}): N = {} ({} LGL nodes), {} obstacle(s), status claimed \"{}\"\n",
                     r.approach, r.nodes, r.nodes + 1, r.obstacles, r.claimed_status);
  out += format_checks_text(r.summary, r.violations, r.tolerance);
  if (r.obstacles > 0 && r.min_clearance_node >= 0)
    out += fmt::format("closest approach at the nodes: h - level = {:.6g} at node {}, obstacle {}\n",
                       r.min_clearance_margin, r.min_clearance_node, r.min_clearance_obstacle);
  out += fmt::format("recomputed: t_f = {:.6g} s, Eq. 3 cost (LGL quadrature) = {:.10g}, max |defect| = {:.3g}",
                     r.final_time, r.recomputed_cost_eq3, r.defect_max);
  if (r.defect_max_node >= 0)
    out += fmt::format(" (node {}, {}; tolerance {:g})", r.defect_max_node, ocp_state_name(r.defect_max_state),
                       r.defect_tolerance);
  out += "\n";
  out += "flown path: (T, bank, alpha) from Eq. 9 at each instant on the collocation polynomial of (v, gamma, a, "
         "omega_gamma, omega_psi)\n";
  out += format_flown_text(r.flyability, r.flown, "node ", r.nodes);
  for (const auto& n : r.notes) out += "note: " + n + "\n";
  if (r.feasible)
    out += "verdict: FEASIBLE (every constraint holds at the nodes to 1e-6, every defect within "
           "defect_tolerance)\n";
  else
    out += fmt::format("verdict: {} ({} violation(s))\n", r.verdict() == "refuted" ? "REFUTED" : "INFEASIBLE",
                       r.violations.size());
  return out;
}

nlohmann::json ocp_report_to_json(const OcpVerifyReport& r) {
  nlohmann::json j;
  j["kind"] = "ocp_lgl";
  j["verdict"] = r.verdict();
  j["feasible"] = r.feasible;
  j["claimed_status"] = r.claimed_status;
  j["approach"] = r.approach;
  j["nodes"] = r.nodes;
  j["obstacles"] = r.obstacles;
  j["tolerance"] = r.tolerance;
  j["defect_tolerance"] = r.defect_tolerance;
  j["checks"] = checks_to_json(r.summary);
  j["violations"] = violations_to_json(r.violations);
  j["min_clearance_margin"] = number(r.min_clearance_margin);
  j["recomputed_cost_eq3"] = number(r.recomputed_cost_eq3);
  j["defect_max"] = number(r.defect_max);
  if (r.defect_max_node >= 0)
    j["defect_max_at"] = {{"node", r.defect_max_node}, {"state", ocp_state_name(r.defect_max_state)}};
  j["final_time"] = number(r.final_time);
  j["flyability"] = flyability_to_json(r.flyability);
  j["flown"] = flown_to_json(r.flyability, r.flown);
  j["flown"]["controls"] = "Eq. 9 on the collocation polynomial";
  j["notes"] = r.notes;
  return j;
}

}  // namespace trajgen
