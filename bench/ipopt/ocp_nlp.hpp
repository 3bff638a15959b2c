// The LGL-collocated simplified optimal-control problem (problem.md Sec. 4,
// docs/ocp.md) as a smooth NLP for Ipopt, with the constraint set trajgen's
// OCP solver enforces and its final check judges, every value and first
// derivative from the runtime's own C model (runtime/tg_ocp_model.h,
// tg_model.h: tg_ocp_defects, tg_ocp_cost, tg_ocp_node_clearance,
// tg_control_rows), so the two solvers cannot disagree on the problem.
//
// Unknowns z: the node states X_i = (x, y, z, v, gamma, psi) at z[6 i + k],
// the simplified controls U_i = (a, omega_gamma, omega_psi) at
// z[6 (N+1) + 3 i + k], i = 0..N, then t_f at z[9 (N+1)] (tg_ocp_model.h's
// node-major layout, so x = z and u = z + 6 (N+1)).
//
// Bounds: the spec's state bounds at every node, X_0 fixed at the start,
// node N's position fixed at the goal (Eq. 4), t_f in the spec's
// final_time; U free (its bounds are rows).
//
// Rows, in this order:
//   6 (N+1) defects   sum_j D_ij X_jk - (t_f/2) f_k(X_i, U_i) = 0, row 6 i + k
//   8 (N+1) control   per node i: the six rows of tg_control_rows at the
//                     node's own state with Table 4's bounds, then its rows 0
//                     and 1 with the exact-thrust bounds, each <= 0: the same
//                     set as tg_ocp_node_control_rows's max(Table 4, exact)
//                     rows, written as smooth rows
//   N K clearance     h_j(P_i, t_i) - level_j >= 0, nodes i = 1..N (node 0 is
//                     the fixed start, clear by the scenario rules), every
//                     obstacle j, level_j = tg_clearance_level
// Cost: Eq. 3 by LGL quadrature (tg_ocp_cost), Table 5 weights of the spec.
//
// Hessian of the Lagrangian: the runtime gives first derivatives only, so
// it is formed by central differences of those analytic first derivatives,
// node block by node block: every term of the Lagrangian but the constant D
// depends on one node's (X_i, U_i) and t_f only, so the Hessian is a 10 x 10
// block per node (t_f shared), each column two evaluations of the node's
// gradient (accurate to ~1e-9 relative; docs/benchmarks.md, "The paper's
// three approaches", says why not Ipopt's limited-memory quasi-Newton).
#pragma once
#include <string>
#include <vector>

#include "ipopt/runtime_vehicle.hpp"
#include "ocp/lgl.hpp"
#include "host/runtime_abi.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

extern "C" {
#include "tg_model.h"
#include "tg_ocp_model.h"
}

namespace trajgen::ipopt {

// The runtime's parameters from an OCP spec: vehicle, control bounds, eps_s,
// eps_c, standoff (what tg_control_rows and tg_clearance_level read).
tg_params ocp_runtime_params(const OcpSpec& spec);
tg_vehicle ocp_runtime_vehicle(const OcpSpec& spec);

// What a point of the OCP satisfies, to the feasibility tolerance (formats.md
// 1e-6) and the spec's scp.defect_tolerance: the claim of "status": "feasible"
// in an OCP trajectory file (docs/benchmarks.md, "The paper's three
// approaches"). Every violation is >= 0 (0: holds); NaN counts as +inf.
struct OcpCheck {
  double start = 0;       // max |X_0 - start|
  double goal = 0;        // max |position_N - goal|
  double state_bounds = 0;
  double final_time = 0;
  double clearance = 0;   // max (level - h), every node 0..N at its time, every obstacle
  double control = 0;     // max of tg_ocp_node_control_rows over the nodes
  double recovery = 0;    // thrust, bank, alpha of Eq. 9 at every node outside their bounds (inf: no solution)
  double defect_max = 0;  // max |collocation defect|
  double cost = 0;        // Eq. 3 by LGL quadrature
  bool feasible = false;  // every violation <= tolerance and defect_max <= defect_tolerance, cost finite
  double max_violation() const;
};

class OcpNlp {
 public:
  OcpNlp(const OcpSpec& spec, const Scenario& scenario);

  int nodes() const { return n_ + 1; }
  int variables() const { return 9 * (n_ + 1) + 1; }
  int state_index(int node, int k) const { return 6 * node + k; }
  int control_index(int node, int k) const { return 6 * (n_ + 1) + 3 * node + k; }
  int tf_index() const { return 9 * (n_ + 1); }
  int constraints() const { return static_cast<int>(row_lower_.size()); }
  int defect_row(int node, int k) const { return 6 * node + k; }
  int control_row(int node, int r) const { return 6 * (n_ + 1) + 8 * node + r; }
  int clearance_row(int node, int j) const { return 14 * (n_ + 1) + (node - 1) * obstacles() + j; }
  int obstacles() const { return c_.sc.n_obstacles; }

  const tg_lgl_grid& grid() const { return grid_view_; }
  const tg_scenario& c_scenario() const { return c_.sc; }
  const tg_params& params() const { return prm_; }
  const tg_ocp_weights& weights() const { return weights_; }
  const OcpSpec& spec() const { return spec_; }

  void variable_bounds(double* lower, double* upper) const;
  const std::vector<double>& constraint_lower() const { return row_lower_; }
  const std::vector<double>& constraint_upper() const { return row_upper_; }

  // The cold start (tg_ocp_cold_start, approach 1) as z; throws InputError
  // when the runtime refuses it.
  std::vector<double> cold_start() const;
  // The warm start from a geometric trajectory's points (tg_ocp_warm_start
  // with `controls` = TG_OCP_WARM_CONTROLS_*, approach 3); throws InputError.
  std::vector<double> warm_start(const std::vector<tg_point>& points, int controls) const;
  void set_start(const std::vector<double>& z);
  const std::vector<double>& start() const { return start_; }

  // Remembers z; false if the cost or a row is not finite there.
  bool set_point(const double* z);
  double objective() const;
  void objective_gradient(double* gradient) const;
  void constraint_values(double* g) const;
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  void jacobian_values(double* values) const;
  int hessian_nonzeros() const { return static_cast<int>(hess_rows_.size()); }
  const std::vector<int>& hessian_rows() const { return hess_rows_; }
  const std::vector<int>& hessian_cols() const { return hess_cols_; }
  void hessian_values(double objective_factor, const double* multipliers, double* values) const;

  // The gradient of node i's part of the Lagrangian, sigma * its cost term
  // + the multipliers' rows, with respect to its locals (X_i, U_i, t_f) at
  // `local` (10 numbers): what the Hessian differentiates; public for tests.
  void node_lagrangian_gradient(int node, const double local[10], double sigma, const double* multipliers,
                                double gradient[10]) const;

  // The constraints at z, judged as the OCP trajectory file's "feasible" claims.
  OcpCheck check(const std::vector<double>& z, double tolerance = 1e-6) const;

 private:
  void build_structure();
  int local_global(int node, int l) const;  // l = 0..5 state, 6..8 control, 9 t_f

  OcpSpec spec_;
  int n_;
  ocp::LglGrid grid_;
  tg_lgl_grid grid_view_{};
  CScenario c_;
  tg_params prm_{};
  tg_ocp_weights weights_{};
  std::vector<double> level_;  // per obstacle
  std::vector<double> start_;
  std::vector<double> row_lower_, row_upper_;
  std::vector<int> jac_rows_, jac_cols_;
  // Jacobian values are added in a fixed order of terms; term t goes to entry jac_slot_[t].
  std::vector<int> jac_slot_;
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<int> hess_slot_;  // per node, 10 x 10 locals (row-major, lower part used): entry index
  std::vector<double> z_;
};

}  // namespace trajgen::ipopt
