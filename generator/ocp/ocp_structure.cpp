#include "ocp/ocp_structure.hpp"

#include <algorithm>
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

// A matrix built entry by entry, each entry's position in the CSC value
// array going to the table slot it was added for.
class TrackedMatrix {
 public:
  explicit TrackedMatrix(int cols) : builder_(cols) {}
  // Entry (row, col), its position appended to table.
  void add(int row, int col, std::vector<int>& table) {
    builder_.add(row, col, 1.0);
    table.push_back(-1);
    slots_.push_back({row, col, &table, table.size() - 1});
  }
  // A structurally zero entry of a table.
  static void absent(std::vector<int>& table) { table.push_back(-1); }
  void finish(int rows, CscPattern& pattern) {
    std::vector<double> unused;
    builder_.finish(rows, pattern, unused);
    for (const Slot& s : slots_) {
      const auto first = pattern.rowind.begin() + pattern.colptr[s.col];
      const auto last = pattern.rowind.begin() + pattern.colptr[s.col + 1];
      const auto it = std::lower_bound(first, last, s.row);
      (*s.table)[s.index] = static_cast<int>(it - pattern.rowind.begin());
    }
  }

 private:
  struct Slot {
    int row, col;
    std::vector<int>* table;
    std::size_t index;
  };
  CscBuilder builder_;
  std::vector<Slot> slots_;
};

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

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
  TrackedMatrix P(n), A(n), G(n);
  for (int j = 0; j < n; ++j) P.add(j, j, s.p_diag_pos);
  std::vector<int> off_diagonal;  // the block's (a, b), a < b, of every node
  for (int i = 0; i < nodes; ++i)
    for (int a = kX; a <= kZ; ++a)
      for (int b = a + 1; b <= kZ; ++b) P.add(s.node_variable(i, a), s.node_variable(i, b), off_diagonal);

  // A: defect (i, k) = sum_j D_ij X_{j,k} - (t_f/2) f_k(X_i, U_i) + nu+ - nu-,
  // linearised: D's entries (dense over the nodes of state k), f_k's
  // node-local unknowns, t_f, the two virtual controls. D_ii and f_k's
  // entries never meet: f_k does not depend on state k.
  for (int i = 0; i < nodes; ++i)
    for (int j = 0; j < nodes; ++j)
      for (int k = 0; k < kStates; ++k) {
        if (grid.D(i, j) != 0.0)
          A.add(s.row_defect + kStates * i + k, s.node_variable(j, k), s.defect_d_pos);
        else
          TrackedMatrix::absent(s.defect_d_pos);
      }
  for (int i = 0; i < nodes; ++i)
    for (int k = 0; k < kStates; ++k) {
      const int row = s.row_defect + kStates * i + k;
      const std::vector<int> locals = dynamics_locals(k);
      for (int local = 0; local < kNodeUnknowns; ++local) {
        if (contains(locals, local))
          A.add(row, s.node_variable(i, local), s.defect_local_pos);
        else
          TrackedMatrix::absent(s.defect_local_pos);
      }
      A.add(row, s.final_time, s.defect_tf_pos);
      A.add(row, s.nu_plus + kStates * i + k, s.defect_nu_plus_pos);
      A.add(row, s.nu_minus + kStates * i + k, s.defect_nu_minus_pos);
    }
  for (int k = 0; k < kStates; ++k) A.add(s.row_start + k, s.node_variable(0, k), s.start_pos);
  for (int c = kX; c <= kZ; ++c) A.add(s.row_goal + c, s.node_variable(last, c), s.goal_pos);

  // G: clearance of every slot of nodes 1..N (position, t_f through the
  // moving obstacles' centres at t_i, the node's slack) ...
  for (int i = 1; i < nodes; ++i)
    for (int k = 0; k < s.slots; ++k) {
      const int row = s.row_clearance + (i - 1) * s.slots + k;
      for (int c = kX; c <= kZ; ++c) G.add(row, s.node_variable(i, c), s.clearance_pos);
      G.add(row, s.final_time, s.clearance_pos);
      G.add(row, s.slack_clearance + (i - 1), s.clearance_pos);
    }
  // ... the control rows of every node at its own state, with its slack ...
  for (int i = 0; i < nodes; ++i)
    for (int r = 0; r < kControlRows; ++r) {
      const int row = s.row_control + kControlRows * i + r;
      const std::vector<int> locals = control_locals(r);
      for (int local = 0; local < kNodeUnknowns; ++local) {
        if (contains(locals, local))
          G.add(row, s.node_variable(i, local), s.control_pos);
        else
          TrackedMatrix::absent(s.control_pos);
      }
      G.add(row, s.slack_control + i, s.control_pos);
    }
  // ... every virtual control and slack >= 0, and the box of the node
  // unknowns and t_f (lower: -w <= -lo, upper: w <= hi).
  for (int e = 0; e < slacks; ++e) G.add(s.row_slack + e, s.nu_plus + e, s.slack_pos);
  for (int j = 0; j < s.n_primary(); ++j) {
    G.add(s.row_lower + j, j, s.lower_pos);
    G.add(s.row_upper + j, j, s.upper_pos);
  }

  s.pattern.n = n;
  s.pattern.p = p;
  s.pattern.m = m;
  P.finish(n, s.pattern.P);
  A.finish(p, s.pattern.A);
  G.finish(m, s.pattern.G);
  // The position block of every node, both triangles: its diagonal is P's.
  for (int i = 0; i < nodes; ++i)
    for (int a = kX; a <= kZ; ++a)
      for (int b = kX; b <= kZ; ++b) {
        const int lo = std::min(a, b), hi = std::max(a, b);
        s.p_block_pos.push_back(lo == hi ? s.p_diag_pos[s.node_variable(i, a)]
                                         : off_diagonal[3 * i + (lo == kX ? hi - 1 : 2)]);
      }
  return s;
}

}  // namespace trajgen::ocp
