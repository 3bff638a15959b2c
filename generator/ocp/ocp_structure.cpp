#include "ocp/ocp_structure.hpp"

#include <stdexcept>
#include "qp/csc_builder.hpp"

namespace trajgen::ocp {

namespace {

enum Local { kX = 0, kY, kZ, kV, kGamma, kPsi, kA, kOmegaGamma, kOmegaPsi };

// Node-local unknowns of f_k (Eq. 8) besides the states D couples:
// x' = v cos psi cos gamma, y' = v sin psi cos gamma, z' = v sin gamma,
// v' = a, gamma' = omega_gamma, psi' = omega_psi.
std::vector<int> dynamics_locals(int k) {
  switch (k) {
    case kX:
    case kY: return {kV, kGamma, kPsi};
    case kZ: return {kV, kGamma};
    case kV: return {kA};
    case kGamma: return {kOmegaGamma};
    default: return {kOmegaPsi};
  }
}

// Node-local unknowns of control row r (tg_ocp_node_control_rows' order):
// rows 0-1 (acceleration, each the larger of Table 4's and the exact-thrust
// row: thrust from Eq. 9 depends on all three controls), rows 2-3 (omega_gamma
// bounds of v and gamma), rows 4-5 (omega_psi within +-eps_c / cos gamma).
std::vector<int> control_locals(int r) {
  if (r < 2) return {kV, kGamma, kA, kOmegaGamma, kOmegaPsi};
  if (r < 4) return {kV, kGamma, kOmegaGamma};
  return {kGamma, kOmegaPsi};
}

}  // namespace

OcpStructure build_ocp_structure(const OcpSpec& spec, const LglGrid& grid) {
  if (grid.n != spec.nodes) throw std::invalid_argument("build_ocp_structure: the grid is not of the spec's degree");
  if (spec.nodes < 1 || spec.obstacle_slots < 0)
    throw std::invalid_argument("build_ocp_structure: needs N >= 1 and K >= 0");
  OcpStructure s;
  s.nodes = spec.nodes + 1;
  s.slots = spec.obstacle_slots;
  const int nodes = s.nodes, last = nodes - 1;
  const int defects = kStates * nodes;

  s.final_time = kNodeUnknowns * nodes;
  s.nu_plus = s.final_time + 1;
  s.nu_minus = s.nu_plus + defects;
  s.slack_clearance = s.nu_minus + defects;
  s.slack_control = s.slack_clearance + last;
  const int n = s.slack_control + nodes;
  const int slacks = n - s.nu_plus;  // every unknown after t_f is >= 0

  s.row_defect = 0;
  s.row_start = defects;
  s.row_goal = s.row_start + kStates;
  const int p = s.row_goal + 3;

  s.row_clearance = 0;
  s.row_control = last * s.slots;
  s.row_slack = s.row_control + kControlRows * nodes;
  s.row_lower = s.row_slack + slacks;
  s.row_upper = s.row_lower + s.n_primary();
  const int m = s.row_upper + s.n_primary();

  // P: a diagonal for every unknown (the convexified cost, the trust
  // region's proximal term), the 3 x 3 position block of every node (the
  // robustness term's Hessian, made positive semidefinite by the runtime).
  CscBuilder P(n), A(n), G(n);
  std::vector<double> unused;
  for (int j = 0; j < n; ++j) P.add(j, j, 1.0);
  for (int i = 0; i < nodes; ++i)
    for (int a = kX; a <= kZ; ++a)
      for (int b = a + 1; b <= kZ; ++b) P.add(s.node_variable(i, a), s.node_variable(i, b), 1.0);

  // A: defect (i, k) = sum_j D_ij X_{j,k} - (t_f/2) f_k(X_i, U_i) + nu+ - nu-,
  // linearised: D's entries (dense over the nodes of state k), f_k's
  // node-local unknowns, t_f, the two virtual controls.
  for (int i = 0; i < nodes; ++i)
    for (int k = 0; k < kStates; ++k) {
      const int row = s.row_defect + kStates * i + k;
      for (int j = 0; j < nodes; ++j)
        if (grid.D(i, j) != 0.0) A.add(row, s.node_variable(j, k), 1.0);
      for (int local : dynamics_locals(k)) A.add(row, s.node_variable(i, local), 1.0);
      A.add(row, s.final_time, 1.0);
      A.add(row, s.nu_plus + kStates * i + k, 1.0);
      A.add(row, s.nu_minus + kStates * i + k, 1.0);
    }
  for (int k = 0; k < kStates; ++k) A.add(s.row_start + k, s.node_variable(0, k), 1.0);
  for (int c = kX; c <= kZ; ++c) A.add(s.row_goal + c, s.node_variable(last, c), 1.0);

  // G: clearance of every slot of nodes 1..N (position, t_f through the
  // moving obstacles' centres at t_i, the node's slack) ...
  for (int i = 1; i < nodes; ++i)
    for (int k = 0; k < s.slots; ++k) {
      const int row = s.row_clearance + (i - 1) * s.slots + k;
      for (int c = kX; c <= kZ; ++c) G.add(row, s.node_variable(i, c), 1.0);
      G.add(row, s.final_time, 1.0);
      G.add(row, s.slack_clearance + (i - 1), 1.0);
    }
  // ... the control rows of every node at its own state, with its slack ...
  for (int i = 0; i < nodes; ++i)
    for (int r = 0; r < kControlRows; ++r) {
      const int row = s.row_control + kControlRows * i + r;
      for (int local : control_locals(r)) G.add(row, s.node_variable(i, local), 1.0);
      G.add(row, s.slack_control + i, 1.0);
    }
  // ... every virtual control and slack >= 0, and the box of the node
  // unknowns and t_f (lower: -w <= -lo, upper: w <= hi).
  for (int e = 0; e < slacks; ++e) G.add(s.row_slack + e, s.nu_plus + e, -1.0);
  for (int j = 0; j < s.n_primary(); ++j) {
    G.add(s.row_lower + j, j, -1.0);
    G.add(s.row_upper + j, j, 1.0);
  }

  s.pattern.n = n;
  s.pattern.p = p;
  s.pattern.m = m;
  P.finish(n, s.pattern.P, unused);
  A.finish(p, s.pattern.A, unused);
  G.finish(m, s.pattern.G, unused);
  return s;
}

}  // namespace trajgen::ocp
