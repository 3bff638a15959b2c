// Independent verification of an OCP trajectory (docs/verification.md, "OCP
// trajectories"): from the spec, the scenario and the file's numbers alone,
// in double and long double on the host, with the generator's own LGL grid
// (generator/ocp/lgl.hpp), never the runtime that produced the file. Judges
// every constraint a "feasible" status claims at the LGL nodes (to 1e-6,
// formats.md; the collocation defects to the spec's scp.defect_tolerance),
// recomputes Eq. 3, and flies Eq. 1 under the recovered original controls
// to measure Ad and the flown path's clearance.
#pragma once
#include <string>
#include <vector>
#include "spec/ocp_spec.hpp"
#include "spec/ocp_trajectory.hpp"
#include "spec/scenario.hpp"
#include "verify/check_ledger.hpp"
#include "verify/flight_model.hpp"
#include "verify/flown_path.hpp"

namespace trajgen {

struct OcpVerifyReport {
  bool feasible = false;        // every check holds (the verdict)
  std::string claimed_status;   // the file's status word
  std::string approach;
  int nodes = 0;                // N (the file has N + 1 rows)
  int obstacles = 0;
  double tolerance = 1e-6;      // bounds, clearance, boundary conditions, times
  double defect_tolerance = 0;  // the spec's scp.defect_tolerance
  std::vector<CheckSummary> summary;   // one per check, in check_names() order
  std::vector<Violation> violations;   // every one (point = node index)
  std::vector<std::string> notes;      // facts that do not decide the verdict
  double min_clearance_margin = 0;     // min over nodes and obstacles of h - level
  int min_clearance_node = -1, min_clearance_obstacle = -1;
  double defect_max = 0;               // max |D X - (t_f/2) f(X, U)|, recomputed
  int defect_max_node = -1, defect_max_state = -1;
  double recomputed_cost_eq3 = 0;      // Eq. 3 by LGL quadrature, Table 5 weights
  double final_time = 0;               // the file's t_f
  std::vector<double> t;               // t_i = t_f (tau_i + 1)/2
  std::vector<OriginalControls> recovered;  // Eq. 9 inverted at each node's (v_i, gamma_i, U_i)
  std::vector<char> recovered_ok;
  Flyability flyability;               // Ad over nodes 1 ... N
  FlownPath flown;                     // "segment" i = the interval from node i-1 to node i

  static const std::vector<std::string>& check_names();
  const CheckSummary& summary_of(const std::string& check) const;
  // "feasible"; "refuted" when the file claims "feasible" and a check fails;
  // else "infeasible".
  std::string verdict() const;
};

// Names of the state components, in X's order (x, y, z, v, gamma, psi).
const char* ocp_state_name(int k);

OcpVerifyReport verify_ocp_trajectory(const OcpSpec& spec, const Scenario& scenario, const OcpTrajectory& trajectory);

}  // namespace trajgen
