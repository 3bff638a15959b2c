#include "ipopt/solve_ocp_with_ipopt.hpp"

#include <cmath>

#include "ipopt/ipopt_problem.hpp"

extern "C" {
#include "tg_recover.h"
}

namespace trajgen::ipopt {

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

OcpIpoptAnswer solve_ocp_with_ipopt(OcpNlp& nlp, const std::vector<IpoptOption>& overrides) {
  Ipopt::SmartPtr<NlpAdapter<OcpNlp>> problem = new NlpAdapter<OcpNlp>(nlp);
  OcpIpoptAnswer answer;
  // bound_relax_factor 0: Ipopt's default relaxes every bound by 1e-8
  // relative and at the end moves the point back inside the original bounds
  // (honor_original_bounds), which moves fixed-by-D defects by up to
  // D_max * 1e-8 * |bound| ~ 1e-4 (seed 1: defect 3.4e-5 after
  // Solve_Succeeded); without the relaxation Ipopt's point is its own.
  std::vector<IpoptOption> options = {{"bound_relax_factor", "0.0"}};
  options.insert(options.end(), overrides.begin(), overrides.end());
  answer.run = optimize_tnlp(problem, options);
  answer.z = problem->solution();
  answer.evaluation_failures = problem->evaluation_failures();
  if (answer.z.size() == static_cast<size_t>(nlp.variables())) answer.check = nlp.check(answer.z);
  return answer;
}

nlohmann::json ocp_trajectory_json(const OcpNlp& nlp, const OcpIpoptAnswer& a, const std::string& approach) {
  const bool have_point = a.z.size() == static_cast<size_t>(nlp.variables());
  const bool feasible = have_point && a.check.feasible;
  nlohmann::json j = {{"kind", "ocp_lgl"},
                      {"approach", approach},
                      {"status", feasible ? std::string("feasible") : a.run.status_word},
                      {"iterations", a.run.iterations},
                      {"qp_iterations", 0},
                      {"solve_time_s", a.run.solve_time_s}};
  j["ipopt_status"] = a.run.status_word;
  j["evaluation_failures"] = a.evaluation_failures;
  j["hessian"] = "central differences of the runtime's analytic first derivatives, per node block";
  if (!have_point) {
    j["final_time"] = nullptr;
    j["cost"] = j["cost_eq3"] = j["defect_max"] = nullptr;
    j["points"] = nlohmann::json::array();
    return j;
  }
  const double tf = a.z[static_cast<size_t>(nlp.tf_index())];
  j["final_time"] = number(tf);
  j["cost"] = j["cost_eq3"] = number(a.check.cost);
  j["defect_max"] = number(a.check.defect_max);
  j["max_violation"] = number(a.check.max_violation());
  j["violations"] = {{"start", number(a.check.start)},           {"goal", number(a.check.goal)},
                     {"state_bounds", number(a.check.state_bounds)}, {"final_time", number(a.check.final_time)},
                     {"clearance", number(a.check.clearance)},   {"control", number(a.check.control)},
                     {"recovery", number(a.check.recovery)}};
  const tg_vehicle veh = ocp_runtime_vehicle(nlp.spec());
  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < nlp.nodes(); ++i) {
    const double* x = a.z.data() + nlp.state_index(i, 0);
    const double* u = a.z.data() + nlp.control_index(i, 0);
    double orig[3] = {NAN, NAN, NAN};
    tg_recover_node_controls(&veh, x[TG_OCP_V], x[TG_OCP_GAMMA], u, orig);  // the best iterate if it fails
    points.push_back({{"t", number(tg_ocp_node_time(nlp.grid().tau[i], tf))},
                      {"x", number(x[0])}, {"y", number(x[1])}, {"z", number(x[2])},
                      {"v", number(x[3])}, {"gamma", number(x[4])}, {"psi", number(x[5])},
                      {"a", number(u[0])}, {"omega_gamma", number(u[1])}, {"omega_psi", number(u[2])},
                      {"thrust", number(orig[0])}, {"bank", number(orig[1])}, {"alpha", number(orig[2])}});
  }
  j["points"] = points;
  return j;
}

}  // namespace trajgen::ipopt
