// The peer solver: Ipopt (3.11, MUMPS, exact Hessian) on the same geometric
// NLP that trajgen's SCP solves (with the runtime's midpoint control rows and
// sampled segment clearance, geometric_nlp.hpp), from the paper's start or
// any other (start_points.hpp).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "ipopt/geometric_nlp.hpp"
#include "ipopt/ipopt_app.hpp"

namespace trajgen::ipopt {

// Options: default_ipopt_options() (ipopt_app.hpp); `overrides` are set after.

struct IpoptRun {
  int return_code = 0;          // Ipopt::ApplicationReturnStatus
  std::string status_word;      // e.g. "Solve_Succeeded", "Invalid_Number_Detected"
  int iterations = 0;
  double solve_time_s = 0;      // wall time of OptimizeTNLP alone
  double objective = 0;
  int evaluation_failures = 0;  // points where the functions were not finite
  std::vector<double> unknowns; // final (x, y, z, v)_i then t_i, empty if Ipopt gave none
  int rounds = 1;               // solves made (exchange rounds); time and iterations are their sums
  int extra_samples = 0;        // sample rows the rounds added
};

// One solve: which rows, where it starts, which options.
struct IpoptSetup {
  NlpOptions nlp;
  // Exchange rounds: after a solve whose point the verifier finds below the
  // level along some segment, that (segment, obstacle)'s argmin becomes one
  // more sample row and Ipopt solves again from its last point; at most this
  // many solves in all (1: the fixed samples only).
  int rounds = 3;
  std::vector<double> start;           // 4N unknowns (times added); empty: the paper's start
  std::vector<IpoptOption> overrides;  // e.g. {"max_iter", "500"}, {"max_cpu_time", "10"}
};

IpoptRun run_ipopt(const Spec& spec, const Scenario& scenario, const IpoptSetup& setup);
IpoptRun run_ipopt(const Spec& spec, const Scenario& scenario,
                   const std::vector<IpoptOption>& overrides = {});

// P_0..P_{N+1} from the unknowns (the first 4N: x, y, z, v), everything else
// recovered by tg_recover.
Trajectory trajectory_from_unknowns(const Spec& spec, const Scenario& scenario,
                                    const std::vector<double>& unknowns);

// The Trajectory of a run: status "feasible" exactly when its points pass
// verify_trajectory's whole verdict (points, segments, recovered controls),
// whatever Ipopt's own status (a verified point is a feasible point; Ipopt
// does not see the exact segment minimum, only samples); else the Ipopt
// status word. iterations = Ipopt iterations; extra: ipopt_status,
// points_feasible, geometric_feasible, evaluation_failures.
Trajectory trajectory_from_run(const Spec& spec, const Scenario& scenario, const IpoptRun& run);
// run_ipopt + trajectory_from_run, in this process (see zeroed_stack.hpp on
// why trajgen_compare runs each solve in a fresh process instead).
Trajectory solve_with_ipopt(const Spec& spec, const Scenario& scenario);

// A run as JSON (doubles round-trip exactly), for a solve in another process.
nlohmann::json ipopt_run_to_json(const IpoptRun& run);
IpoptRun ipopt_run_from_json(const nlohmann::json& j);
nlohmann::json ipopt_setup_to_json(const IpoptSetup& setup);
IpoptSetup ipopt_setup_from_json(const nlohmann::json& j);

// Ipopt's own derivative checker (second order) at the paper's start,
// its report written to `report_path`.
struct DerivativeTestResult {
  bool ran = false;             // the checker's summary line was found
  int errors = 0;               // entries it flagged
  std::string summary;          // its summary line
};
DerivativeTestResult ipopt_derivative_test(const Spec& spec, const Scenario& scenario,
                                           const std::string& report_path);


}  // namespace trajgen::ipopt
