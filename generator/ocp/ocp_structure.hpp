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
// Local variables of a clearance row: the node's x y z, t_f, its slack.
inline constexpr int kClearanceLocals = 5;
namespace clearance_local {
inline constexpr int kPoint = 0, kFinalTime = 3, kSlack = 4;
}
// Local variables of a control row: the node's 9 unknowns (X_i, U_i, in
// node_variable's order), then its slack.
inline constexpr int kControlLocals = kNodeUnknowns + 1;
inline constexpr int kControlLocalSlack = kNodeUnknowns;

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

  // Positions in the CSC value arrays (the layout tables: where the runtime
  // writes each entry), -1 where the entry is structurally zero. Built with
  // the pattern from the same calls, so the two cannot disagree.
  // In A:
  std::vector<int> defect_d_pos;      // [N+1 (i)][N+1 (j)][6 (k)]: D_ij on X_{j,k} in defect (i, k); -1 where D_ij = 0
  std::vector<int> defect_local_pos;  // [N+1 (i)][6 (k)][9 (local)]: -(t_f/2) df_k/d(X_i, U_i); -1 off f_k's unknowns
  std::vector<int> defect_tf_pos;     // [N+1][6]: -f_k / 2
  std::vector<int> defect_nu_plus_pos;   // [N+1][6]: +1
  std::vector<int> defect_nu_minus_pos;  // [N+1][6]: -1
  std::vector<int> start_pos;  // [6]: X_0
  std::vector<int> goal_pos;   // [3]: position of node N
  // In G:
  std::vector<int> clearance_pos;  // [N (nodes 1..N)][K][kClearanceLocals]
  std::vector<int> control_pos;    // [N+1][6][kControlLocals]; -1 off the row's unknowns
  std::vector<int> slack_pos;      // [n - nu_plus]: "-s <= 0" of every nu and slack
  std::vector<int> lower_pos;      // [n_primary()]
  std::vector<int> upper_pos;      // [n_primary()]
  // In P (upper triangle):
  std::vector<int> p_diag_pos;   // [n]
  std::vector<int> p_block_pos;  // [N+1][3][3]: the position block of node i (symmetric: (a, b) and (b, a) alike)

  int n_slacks() const { return pattern.n - nu_plus; }
  // QP variable of state k (0..5) or control kControls + c of node i.
  int node_variable(int i, int local) const { return kNodeUnknowns * i + local; }
};

// Throws std::invalid_argument for sizes the validator refuses anyway.
OcpStructure build_ocp_structure(const OcpSpec& spec, const LglGrid& grid);

}  // namespace trajgen::ocp
