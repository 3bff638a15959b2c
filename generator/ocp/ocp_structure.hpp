// The SCP subproblem of the LGL-collocated OCP (problem.md Sec. 4,
// docs/ocp.md "The SCP subproblem") as a fixed QP structure: which unknowns
// every constraint row and every Hessian entry touches, built symbolically
// from the spec (N, the obstacle slots) and the LGL differentiation matrix.
// The same emitter as the geometric problem's turns it into a solver.
//
// Unknowns, in this order:
//   node blocks  i = 0..N: X_i = (x, y, z, v, gamma, psi), U_i = (a, omega_gamma, omega_psi)
//   t_f
//   virtual controls nu+_{i,k}, nu-_{i,k} >= 0 of the 6 (N+1) defects (elastic
//     defects: D X - (t_f/2) f + nu+ - nu- = 0, penalised by their sum)
//   clearance slacks s_i >= 0, one per node 1..N (shared by its K slot rows)
//   control slacks c_i >= 0, one per node 0..N (shared by its 6 control rows)
// Equalities A: the 6 (N+1) linearised defects (node-major), X_0 = start (6),
// position_N = goal (3). Inequalities G: clearance (N K, node-major), control
// (6 (N+1)), "-slack <= 0" for every nu and slack, then the lower and upper
// rows of every node unknown and t_f (state and Table 4 bounds intersected
// with the trust region; the runtime writes their h).
#pragma once
#include "ocp/lgl.hpp"
#include "qp/qp_problem.hpp"
#include "spec/ocp_spec.hpp"

namespace trajgen::ocp {

inline constexpr int kStates = 6;    // x y z v gamma psi
inline constexpr int kControls = 3;  // a omega_gamma omega_psi
inline constexpr int kNodeUnknowns = kStates + kControls;
inline constexpr int kControlRows = 6;  // tg_ocp_node_control_rows, in its order

struct OcpStructure {
  int nodes = 0;  // N + 1
  int slots = 0;  // K clearance rows per node (nodes 1..N; node 0 is the start)
  QpPattern pattern;

  // Variable offsets.
  int final_time = 0;       // t_f
  int nu_plus = 0;          // 6 (N+1), node-major
  int nu_minus = 0;         // 6 (N+1)
  int slack_clearance = 0;  // N (nodes 1..N)
  int slack_control = 0;    // N + 1
  int n_primary() const { return kNodeUnknowns * nodes + 1; }  // node blocks and t_f
  // Row offsets in A.
  int row_defect = 0;   // 6 (N+1)
  int row_start = 0;    // 6
  int row_goal = 0;     // 3
  // Row offsets in G.
  int row_clearance = 0;  // N K
  int row_control = 0;    // 6 (N+1)
  int row_slack = 0;      // one per nu and slack
  int row_lower = 0;      // n_primary()
  int row_upper = 0;      // n_primary()

  // QP variable of state k (0..5) or control kControls + c of node i.
  int node_variable(int i, int local) const { return kNodeUnknowns * i + local; }
};

// Throws std::invalid_argument for sizes the validator refuses anyway.
OcpStructure build_ocp_structure(const OcpSpec& spec, const LglGrid& grid);

}  // namespace trajgen::ocp
