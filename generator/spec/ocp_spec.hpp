// The optimal-control spec ("kind": "ocp_lgl"): problem.md Sec. 4, the
// simplified OCP of Eqs. 3-8 transcribed by Legendre-Gauss-Lobatto
// collocation on N + 1 nodes, free final time (docs/ocp.md, docs/spec.md
// "OCP spec"). Parsed and validated like the geometric spec (spec.hpp):
// every field required, the first bad field named. The vehicle, the bounds
// and the QP settings are the geometric spec's types, read and checked by
// the same code (spec_parts.hpp).
#pragma once
#include <string>
#include <nlohmann/json.hpp>

#include "spec/spec.hpp"

namespace trajgen {

// Table 5: the weights of Eq. 3 (there is no spacing term).
struct OcpWeights {
  double beta = 2.0;        // lateral, on (y - y_d)^2
  double eta = 2.0;         // vertical, on (z - z_d)^2
  double robustness = 0.5;  // w of Eq. 7
};

// Sequential convex programming settings (runtime defaults), as the
// geometric spec's plus the tolerance on the collocation defects.
struct OcpScpSettings {
  int max_iterations = 60;
  double trust_radius = 10.0;       // initial, in the states' units (m, m/s, rad) and seconds for t_f
  double penalty = 1000.0;          // exact-penalty weight on constraint violation
  double tolerance = 1e-7;          // bounds and clearance at the nodes (formats.md: 1e-6 claimed)
  double defect_tolerance = 1e-6;   // max |D X - (t_f/2) f(X, U)| over the nodes (docs/ocp.md)
};

struct OcpSpec {
  std::string name;            // C identifier; names generated/<name>/
  int nodes = 30;              // N: the LGL degree; the problem has N + 1 nodes tau_0 = -1 ... tau_N = 1
  int obstacle_capacity = 20;  // most obstacles a scenario may hold
  int obstacle_slots = 4;      // clearance rows per node in the emitted QP
  Interval final_time{1.0, 60.0};  // bounds on the free final time t_f, s (t_0 = 0)
  Vehicle vehicle;
  StateBounds state_bounds;      // at every node
  ControlBounds control_bounds;  // (alpha, bank, thrust): Table 4 turns them into bounds on (a, omega_gamma, omega_psi)
  OcpWeights weights;
  double clearance = 0.7;      // epsilon_s: h_j >= epsilon_s at every node (Eq. 5)
  double standoff = 0.0;       // metres from every body (docs/scp_subproblem.md "Standoff"); 0: the paper
  double turn_margin = 0.4;    // epsilon_c of Table 4
  QpSettings qp;
  OcpScpSettings scp;
};

// Sane limits of the validator (docs/spec.md, "OCP spec").
constexpr int kMinOcpNodes = 2;    // N >= 2: at least one interior node
constexpr int kMaxOcpNodes = 100;  // D couples all nodes: (N+1)^2 entries per state
constexpr double kMaxFinalTime = 1e5;  // s

// Parse and validate; throws InputError naming the first bad field. The
// JSON must say "kind": "ocp_lgl" (spec_kind, spec.hpp).
OcpSpec parse_ocp_spec(const nlohmann::json& j);
// With the file path in front of any message.
OcpSpec load_ocp_spec(const std::string& path);
nlohmann::json ocp_spec_to_json(const OcpSpec& s);
// The range checks of parse_ocp_spec on a struct built in C++.
void validate_ocp_spec(const OcpSpec& s);

}  // namespace trajgen
