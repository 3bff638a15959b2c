// trajgen_ocp_ipopt: Ipopt on the LGL-collocated OCP (bench/ipopt/ocp_nlp.hpp),
// the peer of trajgen's OCP solver in the paper's three-approach comparison
// (issue 11; docs/benchmarks.md, "The paper's three approaches"), and the
// Eq. 3 cost of a geometric trajectory on the same LGL nodes.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "common/input_error.hpp"
#include "ipopt/ocp_nlp.hpp"
#include "ipopt/solve_ocp_with_ipopt.hpp"
#include "report/eq3_cost.hpp"
#include "spec/ocp_geometric_view.hpp"
#include "spec/output_file.hpp"
#include "spec/trajectory.hpp"

extern "C" {
#include "tg_ocp_start.h"
}

using namespace trajgen;

namespace {

const char* kHelp =
    "usage: trajgen_ocp_ipopt OCP_SPEC SCENARIO [--warm GEO_TRAJ] [-o OUT] [--max-iter K] [--max-time S]\n"
    "                         [--warm-controls slopes|knots] [--hessian exact|limited-memory]\n"
    "                         [--ipopt-option NAME=VALUE]\n"
    "       trajgen_ocp_ipopt OCP_SPEC SCENARIO --eq3-of GEO_TRAJ [-o OUT]\n"
    "\n"
    "Solves the LGL-collocated simplified OCP of OCP_SPEC (\"kind\": \"ocp_lgl\") on SCENARIO with\n"
    "Ipopt (MUMPS, tol 1e-8, constr_viol_tol 1e-8; the constraint set and the cost of trajgen's\n"
    "OCP solver, from the runtime's C model) from the cold start (tg_ocp_cold_start, approach\n"
    "\"ipopt_cold\") or, with --warm, from the geometric trajectory GEO_TRAJ by PCHIP\n"
    "(tg_ocp_warm_start, approach \"ipopt_warm\"; --warm-controls: slopes, the default of trajgen's\n"
    "OCP loop, or knots). Writes the OCP trajectory file (stdout without -o): \"status\" is\n"
    "\"feasible\" only if this tool's check of every constraint holds (1e-6; defects <=\n"
    "scp.defect_tolerance), else Ipopt's status word. --max-iter K (default 3000), --max-time S\n"
    "(Ipopt's max_cpu_time, default none). --hessian: exact (default: central differences of the\n"
    "analytic first derivatives) or Ipopt's limited-memory quasi-Newton.\n"
    "--eq3-of GEO_TRAJ: no solve; the Eq. 3 cost of the geometric trajectory, its states carried\n"
    "onto the LGL nodes by PCHIP (tg_ocp_warm_start) and integrated by LGL quadrature\n"
    "(tg_ocp_cost): \"cost_eq3\"; beside it \"cost_eq3_piecewise\", Eq. 3 along its straight\n"
    "segments (bench/report/eq3_cost.hpp).\n"
    "Exit status: 0 feasible (--eq3-of: written), 1 not feasible, 2 bad input or usage.\n";

std::vector<tg_point> c_points(const Trajectory& t) {
  std::vector<tg_point> pts;
  for (const TrajectoryPoint& p : t.points)
    pts.push_back(tg_point{p.t, p.x, p.y, p.z, p.v, p.gamma, p.psi, p.a, p.omega_gamma, p.omega_psi, p.thrust,
                           p.bank, p.alpha});
  return pts;
}

int warm_controls(const ParsedArgs& a) {
  const std::string mode = a.value("--warm-controls", "slopes");
  if (mode == "slopes") return TG_OCP_WARM_CONTROLS_SLOPES;
  if (mode == "knots") return TG_OCP_WARM_CONTROLS_KNOTS;
  throw UsageError("--warm-controls takes slopes or knots (got '" + mode + "')");
}

void emit(const ParsedArgs& a, const nlohmann::json& j) {
  if (a.has("-o"))
    write_json_atomically(a.value("-o"), j);
  else
    std::cout << j.dump(2) << "\n";
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int run(const std::vector<std::string>& args) {
  const ParsedArgs a = parse_args(args, {"--warm", "-o", "--max-iter", "--max-time", "--warm-controls", "--hessian",
                                         "--eq3-of", "--ipopt-option"},
                                  {"--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::cout << kHelp;
    return 0;
  }
  if (a.positional.size() != 2) throw UsageError("expected OCP_SPEC SCENARIO (try --help)");
  if (a.has("--eq3-of") && (a.has("--warm") || a.has("--max-iter") || a.has("--max-time") || a.has("--hessian")))
    throw UsageError("--eq3-of solves nothing: it takes only -o and --warm-controls");
  const long long max_iter = whole_number(a, "--max-iter", 3000, 0, 1000000);
  const double max_time = number_between(a, "--max-time", 1e6, 0, 1e7);
  const std::string hessian = a.value("--hessian", "exact");
  if (hessian != "exact" && hessian != "limited-memory")
    throw UsageError("--hessian takes exact or limited-memory (got '" + hessian + "')");
  const int controls = warm_controls(a);
  if (a.has("-o")) check_output_file(a.value("-o"));  // refuse before a long solve

  const OcpSpec spec = load_ocp_spec(a.positional[0]);
  const Spec rules = geometric_view(spec); /* the scenario rules of load_scenario */
  const Scenario scenario = load_scenario(a.positional[1], &rules);
  ipopt::OcpNlp nlp(spec, scenario);

  if (a.has("--eq3-of")) {
    const Trajectory geo = load_trajectory(a.value("--eq3-of"));
    const std::vector<double> z = nlp.warm_start(c_points(geo), controls);
    const double tf = z[static_cast<size_t>(nlp.tf_index())];
    const double lgl = tg_ocp_cost(&nlp.grid(), &nlp.weights(), &nlp.c_scenario(), z.data(), tf, nullptr, nullptr);
    bench::Eq3Weights w;
    w.beta = spec.weights.beta;
    w.eta = spec.weights.eta;
    w.robustness = spec.weights.robustness;
    emit(a, {{"trajectory", a.value("--eq3-of")},
             {"status", geo.status},
             {"final_time", number(tf)},
             {"nodes", spec.nodes},
             {"cost_eq3", number(lgl)},
             {"cost_eq3_method", "PCHIP of the points' states onto the LGL nodes (tg_ocp_warm_start), LGL quadrature (tg_ocp_cost)"},
             {"cost_eq3_piecewise", number(bench::eq3_cost(scenario, geo, w))}});
    return 0;
  }

  std::string approach = "ipopt_cold";
  if (a.has("--warm")) {
    nlp.set_start(nlp.warm_start(c_points(load_trajectory(a.value("--warm"))), controls));
    approach = "ipopt_warm";
  }
  std::vector<ipopt::IpoptOption> overrides = {{"max_iter", std::to_string(max_iter)}};
  if (a.has("--max-time")) overrides.push_back({"max_cpu_time", fmt::format("{:.9e}", max_time)});  // a number, never an integer
  if (hessian == "limited-memory") overrides.push_back({"hessian_approximation", "limited-memory"});
  if (a.has("--ipopt-option")) {  // one more Ipopt option, NAME=VALUE (for diagnosis: print_level=5)
    const std::string o = a.value("--ipopt-option");
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--ipopt-option takes NAME=VALUE (got '" + o + "')");
    overrides.push_back({o.substr(0, eq), o.substr(eq + 1)});
  }
  const ipopt::OcpIpoptAnswer answer = ipopt::solve_ocp_with_ipopt(nlp, overrides);
  nlohmann::json out = ipopt::ocp_trajectory_json(nlp, answer, approach);
  out["hessian"] = hessian == "exact" ? out["hessian"] : nlohmann::json("limited-memory (Ipopt's L-BFGS)");
  emit(a, out);
  return out.at("status") == "feasible" ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "trajgen_ocp_ipopt: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "trajgen_ocp_ipopt: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "trajgen_ocp_ipopt: " << e.what() << "\n";
    return 2;
  }
}
