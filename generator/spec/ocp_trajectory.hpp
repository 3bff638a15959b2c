// An OCP trajectory file (docs/verification.md, "OCP trajectories"): what
// `trajgen solve/refine OCP_SPEC ...` and the Ipopt peer write and
// `trajgen check OCP_SPEC ...` reads. One row per LGL node, node 0 the start:
// the state X_i, the simplified controls U_i and the original controls
// recovered from them at the node's own state. Every field is validated here
// (the first bad one named, InputError); the physics is judged by
// verify/ocp_verifier.hpp.
#pragma once
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "spec/trajectory.hpp"

namespace trajgen {

// The node row has a geometric file's point fields, the same names: t_i, the
// state X_i (x ... psi), U_i (a, omega_gamma, omega_psi) and the original
// controls recovered from U_i at (v_i, gamma_i) by Eq. 9 (thrust, bank, alpha).
using OcpNode = TrajectoryPoint;

struct OcpTrajectory {
  std::string approach;        // "ocp_cold", "ocp_warm", "ipopt_cold", "ipopt_warm"
  std::string status;          // "feasible" claims every constraint (docs/verification.md)
  int iterations = 0;          // SCP (or Ipopt) iterations
  int qp_iterations = 0;       // interior-point iterations summed (0 for Ipopt)
  double solve_time_s = 0;
  double final_time = 0;       // t_f
  double cost = 0;             // Eq. 3 by LGL quadrature (NaN: the file wrote null)
  double cost_eq3 = 0;         // the same number
  double defect_max = 0;       // max |collocation defect| the solver saw (NaN: null)
  std::vector<OcpNode> nodes;  // N + 1 rows, node 0 first
};

// The approaches a file may name.
const std::vector<std::string>& ocp_trajectory_approaches();

// Reads and validates; `nodes` is the spec's N, so exactly N + 1 rows are
// required. Every node number and final_time must be finite (null, which is
// how a NaN is written, is refused naming the field); cost, cost_eq3 and
// defect_max may be null. Unknown fields are ignored (formats.md).
OcpTrajectory parse_ocp_trajectory(const nlohmann::json& j, int nodes);
OcpTrajectory load_ocp_trajectory(const std::string& path, int nodes);
nlohmann::json ocp_trajectory_to_json(const OcpTrajectory& t);

}  // namespace trajgen
