#include "ipopt/ocp_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "common/input_error.hpp"

extern "C" {
#include "tg_ocp_start.h"
#include "tg_recover.h"
}

namespace trajgen::ipopt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFree = 2e19;  // beyond Ipopt's nlp_upper_bound_inf: no bound
constexpr int kLocals = 10;     // a node's X_i (6), U_i (3) and t_f

// The larger violation, NaN as +inf (a NaN never passes a check).
double worse(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return kInf;
  return std::max(a, b);
}
double outside(double v, double lo, double hi) { return worse(0.0, worse(lo - v, v - hi)); }

const Interval& state_interval(const StateBounds& b, int k) {
  const Interval* all[6] = {&b.x, &b.y, &b.z, &b.v, &b.gamma, &b.psi};
  return *all[k];
}

// A sparse pattern in triplet form, each (row, col) once: entry() gives the
// index of an entry, adding it on first use.
class TripletPattern {
 public:
  TripletPattern(int columns, std::vector<int>& rows, std::vector<int>& cols)
      : columns_(columns), rows_(rows), cols_(cols) {}
  int entry(int row, int col) {
    const long long key = static_cast<long long>(row) * columns_ + col;
    auto it = index_.find(key);
    if (it == index_.end()) {
      it = index_.emplace(key, static_cast<int>(rows_.size())).first;
      rows_.push_back(row);
      cols_.push_back(col);
    }
    return it->second;
  }

 private:
  int columns_;
  std::vector<int>& rows_;
  std::vector<int>& cols_;
  std::unordered_map<long long, int> index_;
};

// The 8 smooth control rows of a node (the header's order): tg_control_rows's
// six with Table 4's bounds, then its rows 0 and 1 with the exact-thrust bounds.
struct NodeControlRows {
  tg_state_rows rows[2];
  NodeControlRows(const tg_params& p, const double* x, const double* u) {
    tg_control_rows(&p, x[TG_OCP_V], x[TG_OCP_GAMMA], u[TG_OCP_A], u[TG_OCP_WG], u[TG_OCP_WP], 0, &rows[0]);
    tg_control_rows(&p, x[TG_OCP_V], x[TG_OCP_GAMMA], u[TG_OCP_A], u[TG_OCP_WG], u[TG_OCP_WP], 1, &rows[1]);
  }
  const tg_state_rows& source(int r) const { return rows[r < 6 ? 0 : 1]; }
  static int index(int r) { return r < 6 ? r : r - 6; }
  double value(int r) const { return source(r).g[index(r)]; }
  // d/d(v, gamma, a, omega_gamma, omega_psi), the columns of kControlColumns;
  // d/da is -1 in row 0 (a_lo - a), +1 in row 1 (a - a_hi).
  void partials(int r, double d[5]) const {
    const tg_state_rows& o = source(r);
    const int q = index(r);
    d[0] = o.d_v[q];
    d[1] = o.d_gamma[q];
    d[2] = q == 0 ? -1.0 : (q == 1 ? 1.0 : 0.0);
    d[3] = o.d_wg[q];
    d[4] = o.d_wp[q];
  }
};
// A node's locals (0..5 state, 6..8 control) that the control rows depend on.
constexpr int kControlColumns[5] = {TG_OCP_V, TG_OCP_GAMMA, 6 + TG_OCP_A, 6 + TG_OCP_WG, 6 + TG_OCP_WP};

}  // namespace

tg_params ocp_runtime_params(const OcpSpec& s) {
  tg_params p{};
  p.n_points = s.nodes;
  p.mass = s.vehicle.mass;
  p.air_density = s.vehicle.air_density;
  p.wing_area = s.vehicle.wing_area;
  p.gravity = s.vehicle.gravity;
  p.cd0 = s.vehicle.cd0;
  p.cl_alpha = s.vehicle.cl_alpha;
  p.k_induced = s.vehicle.induced_drag_factor();
  p.alpha_max = s.control_bounds.alpha.hi;
  p.bank_max = s.control_bounds.bank.hi;
  p.thrust_max = s.control_bounds.thrust.hi;
  for (int k = 0; k < 4; ++k) {
    p.lo[k] = state_interval(s.state_bounds, k).lo;
    p.hi[k] = state_interval(s.state_bounds, k).hi;
  }
  p.gamma_lo = s.state_bounds.gamma.lo;
  p.gamma_hi = s.state_bounds.gamma.hi;
  p.beta = s.weights.beta;
  p.eta = s.weights.eta;
  p.robustness = s.weights.robustness;
  p.eps_s = s.clearance;
  p.eps_c = s.turn_margin;
  p.standoff = s.standoff;
  return p;
}

tg_vehicle ocp_runtime_vehicle(const OcpSpec& s) { return runtime_vehicle(s.vehicle, s.control_bounds); }


double OcpCheck::max_violation() const {
  double w = 0;
  for (double v : {start, goal, state_bounds, final_time, clearance, control, recovery}) w = worse(w, v);
  return w;
}

OcpNlp::OcpNlp(const OcpSpec& spec, const Scenario& scenario)
    : spec_(spec), n_(spec.nodes), grid_(ocp::lgl_grid(spec.nodes)), c_(to_c_scenario(scenario)),
      prm_(ocp_runtime_params(spec)), weights_{spec.weights.beta, spec.weights.eta, spec.weights.robustness} {
  grid_view_ = tg_lgl_grid{grid_.n, grid_.nodes.data(), grid_.weights.data(), grid_.d.data()};
  for (int j = 0; j < obstacles(); ++j) level_.push_back(tg_clearance_level(&prm_, &c_.sc.obstacles[j]));
  build_structure();
  start_ = cold_start();
  z_ = start_;
}

int OcpNlp::local_global(int node, int l) const {
  if (l < 6) return state_index(node, l);
  if (l < 9) return control_index(node, l - 6);
  return tf_index();
}

void OcpNlp::build_structure() {
  const int m = n_ + 1, nv = variables();
  TripletPattern jacobian(nv, jac_rows_, jac_cols_);
  auto jac = [&](int row, int col) { jac_slot_.push_back(jacobian.entry(row, col)); };
  // The same loops, in the same order, as jacobian_values.
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < m; ++j)
        if (grid_.D(i, j) != 0.0) jac(defect_row(i, k), state_index(j, k));
      for (int l = 0; l < kLocals; ++l) jac(defect_row(i, k), local_global(i, l));
      row_lower_.push_back(0.0);
      row_upper_.push_back(0.0);
    }
  for (int i = 0; i < m; ++i)
    for (int r = 0; r < 8; ++r) {
      for (int l : kControlColumns) jac(control_row(i, r), local_global(i, l));
      row_lower_.push_back(-kInf);
      row_upper_.push_back(0.0);
    }
  for (int i = 1; i < m; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      for (int col : {state_index(i, 0), state_index(i, 1), state_index(i, 2), tf_index()})
        jac(clearance_row(i, j), col);
      row_lower_.push_back(0.0);
      row_upper_.push_back(kInf);
    }

  // Hessian: node blocks over the locals, whose global indices ascend with
  // l, so l >= l' is the lower triangle; t_f's diagonal is shared.
  TripletPattern hessian(nv, hess_rows_, hess_cols_);
  hess_slot_.assign(static_cast<size_t>(m * kLocals * kLocals), -1);
  for (int i = 0; i < m; ++i)
    for (int a = 0; a < kLocals; ++a)
      for (int b = 0; b <= a; ++b)
        hess_slot_[static_cast<size_t>((i * kLocals + a) * kLocals + b)] =
            hessian.entry(local_global(i, a), local_global(i, b));
}

void OcpNlp::variable_bounds(double* lower, double* upper) const {
  const int m = n_ + 1;
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < 6; ++k) {
      lower[state_index(i, k)] = state_interval(spec_.state_bounds, k).lo;
      upper[state_index(i, k)] = state_interval(spec_.state_bounds, k).hi;
    }
    for (int k = 0; k < 3; ++k) {
      lower[control_index(i, k)] = -kFree;
      upper[control_index(i, k)] = kFree;
    }
  }
  for (int k = 0; k < 6; ++k) lower[state_index(0, k)] = upper[state_index(0, k)] = c_.sc.start[k];
  for (int k = 0; k < 3; ++k) lower[state_index(n_, k)] = upper[state_index(n_, k)] = c_.sc.goal[k];
  lower[tf_index()] = spec_.final_time.lo;
  upper[tf_index()] = spec_.final_time.hi;
}

std::vector<double> OcpNlp::cold_start() const {
  std::vector<double> z(static_cast<size_t>(variables()));
  double tf = 0;
  if (tg_ocp_cold_start(&grid_view_, &c_.sc, spec_.final_time.lo, spec_.final_time.hi, z.data(),
                        z.data() + control_index(0, 0), &tf) != 0)
    throw InputError("scenario: the cold start (tg_ocp_cold_start) refuses it: start and goal coincide or a value is not finite");
  z[static_cast<size_t>(tf_index())] = tf;
  return z;
}

std::vector<double> OcpNlp::warm_start(const std::vector<tg_point>& points, int controls) const {
  std::vector<double> z(static_cast<size_t>(variables()));
  std::vector<double> scratch(static_cast<size_t>(TG_OCP_WARM_SCRATCH_DOUBLES(points.size())));
  double tf = 0;
  const int status = tg_ocp_warm_start(&grid_view_, points.data(), static_cast<int>(points.size()), controls,
                                       scratch.data(), z.data(), z.data() + control_index(0, 0), &tf);
  if (status != 0)
    throw InputError(fmt::format("points: the warm start (tg_ocp_warm_start) refuses the trajectory (status {}): "
                                 "fewer than 2 points, times not increasing, or a value not finite", status));
  z[static_cast<size_t>(tf_index())] = tf;
  return z;
}

void OcpNlp::set_start(const std::vector<double>& z) {
  if (z.size() != static_cast<size_t>(variables()))
    throw std::invalid_argument(fmt::format("OcpNlp::set_start: {} unknowns, the NLP has {}", z.size(), variables()));
  start_ = z;
}

bool OcpNlp::set_point(const double* z) {
  z_.assign(z, z + variables());
  if (!std::isfinite(objective())) return false;
  std::vector<double> g(static_cast<size_t>(constraints()));
  constraint_values(g.data());
  return std::all_of(g.begin(), g.end(), [](double v) { return std::isfinite(v); });
}

double OcpNlp::objective() const {
  return tg_ocp_cost(&grid_view_, &weights_, &c_.sc, z_.data(), z_[static_cast<size_t>(tf_index())], nullptr, nullptr);
}

void OcpNlp::objective_gradient(double* gradient) const {
  std::fill(gradient, gradient + variables(), 0.0);
  tg_ocp_cost(&grid_view_, &weights_, &c_.sc, z_.data(), z_[static_cast<size_t>(tf_index())], gradient,
              gradient + tf_index());
}

void OcpNlp::constraint_values(double* g) const {
  const int m = n_ + 1;
  const double tf = z_[static_cast<size_t>(tf_index())];
  const double* x = z_.data();
  const double* u = z_.data() + control_index(0, 0);
  tg_ocp_defects(&grid_view_, x, u, tf, g + defect_row(0, 0));
  for (int i = 0; i < m; ++i) {
    const NodeControlRows rows(prm_, x + 6 * i, u + 3 * i);
    for (int r = 0; r < 8; ++r) g[control_row(i, r)] = rows.value(r);
  }
  for (int i = 1; i < m; ++i)
    for (int j = 0; j < obstacles(); ++j)
      g[clearance_row(i, j)] =
          tg_ocp_node_clearance(&c_.sc.obstacles[j], x + 6 * i, grid_.nodes[static_cast<size_t>(i)], tf, nullptr,
                                nullptr) - level_[static_cast<size_t>(j)];
}

void OcpNlp::jacobian_values(double* values) const {
  const int m = n_ + 1;
  const double tf = z_[static_cast<size_t>(tf_index())];
  const double* x = z_.data();
  const double* u = z_.data() + control_index(0, 0);
  std::fill(values, values + jac_rows_.size(), 0.0);
  size_t term = 0;
  auto add = [&](double v) { values[jac_slot_[term++]] += v; };
  for (int i = 0; i < m; ++i) {
    double jx[36], ju[18], jt[6];
    tg_ocp_defect_node_jacobian(x + 6 * i, u + 3 * i, tf, jx, ju, jt);
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < m; ++j)
        if (grid_.D(i, j) != 0.0) add(grid_.D(i, j));
      for (int l = 0; l < 6; ++l) add(jx[6 * k + l]);
      for (int l = 0; l < 3; ++l) add(ju[3 * k + l]);
      add(jt[k]);
    }
  }
  for (int i = 0; i < m; ++i) {
    const NodeControlRows rows(prm_, x + 6 * i, u + 3 * i);
    for (int r = 0; r < 8; ++r) {
      double d[5];
      rows.partials(r, d);
      for (double v : d) add(v);
    }
  }
  for (int i = 1; i < m; ++i)
    for (int j = 0; j < obstacles(); ++j) {
      double gp[3], dtf = 0;
      tg_ocp_node_clearance(&c_.sc.obstacles[j], x + 6 * i, grid_.nodes[static_cast<size_t>(i)], tf, gp, &dtf);
      add(gp[0]);
      add(gp[1]);
      add(gp[2]);
      add(dtf);
    }
}

void OcpNlp::node_lagrangian_gradient(int i, const double local[kLocals], double sigma, const double* lambda,
                                      double gradient[kLocals]) const {
  std::fill(gradient, gradient + kLocals, 0.0);
  const double* xi = local;
  const double* ui = local + 6;
  const double tf = local[9];
  const double tau = grid_.nodes[static_cast<size_t>(i)], w = grid_.weights[static_cast<size_t>(i)];
  // Eq. 3's term of node i: (tf/2) w_i L(X_i, t_i), t_i = tf (tau_i + 1)/2.
  double gp[3] = {0, 0, 0}, dt = 0;
  const double L = tg_ocp_running_cost(&weights_, &c_.sc, xi, tg_ocp_node_time(tau, tf), gp, &dt);
  for (int k = 0; k < 3; ++k) gradient[k] += sigma * 0.5 * tf * w * gp[k];
  gradient[9] += sigma * (0.5 * w * L + 0.5 * tf * w * dt * 0.5 * (tau + 1));
  // Defects: only -(tf/2) f(X_i, U_i) is not linear.
  double jx[36], ju[18], jt[6];
  tg_ocp_defect_node_jacobian(xi, ui, tf, jx, ju, jt);
  for (int k = 0; k < 6; ++k) {
    const double lam = lambda[defect_row(i, k)];
    for (int l = 0; l < 6; ++l) gradient[l] += lam * jx[6 * k + l];
    for (int l = 0; l < 3; ++l) gradient[6 + l] += lam * ju[3 * k + l];
    gradient[9] += lam * jt[k];
  }
  const NodeControlRows rows(prm_, xi, ui);
  for (int r = 0; r < 8; ++r) {
    double d[5];
    rows.partials(r, d);
    for (int c = 0; c < 5; ++c) gradient[kControlColumns[c]] += lambda[control_row(i, r)] * d[c];
  }
  if (i == 0) return;  // node 0 has no clearance rows
  for (int j = 0; j < obstacles(); ++j) {
    double gh[3], dtf = 0;
    tg_ocp_node_clearance(&c_.sc.obstacles[j], xi, tau, tf, gh, &dtf);
    const double lam = lambda[clearance_row(i, j)];
    for (int k = 0; k < 3; ++k) gradient[k] += lam * gh[k];
    gradient[9] += lam * dtf;
  }
}

void OcpNlp::hessian_values(double sigma, const double* lambda, double* values) const {
  std::fill(values, values + hess_rows_.size(), 0.0);
  const int m = n_ + 1;
  for (int i = 0; i < m; ++i) {
    double local[kLocals];
    for (int l = 0; l < kLocals; ++l) local[l] = z_[static_cast<size_t>(local_global(i, l))];
    double h[kLocals][kLocals];  // h[a][c]: d gradient_a / d local_c
    for (int c = 0; c < kLocals; ++c) {
      // Central differences of the analytic gradient: step ~ eps^(1/3) relative.
      const double step = 6e-6 * std::max(1.0, std::fabs(local[c]));
      double plus[kLocals], minus[kLocals], gp[kLocals], gm[kLocals];
      std::copy(local, local + kLocals, plus);
      std::copy(local, local + kLocals, minus);
      plus[c] += step;
      minus[c] -= step;
      node_lagrangian_gradient(i, plus, sigma, lambda, gp);
      node_lagrangian_gradient(i, minus, sigma, lambda, gm);
      const double width = plus[c] - minus[c];
      for (int a = 0; a < kLocals; ++a) h[a][c] = (gp[a] - gm[a]) / width;
    }
    for (int a = 0; a < kLocals; ++a)
      for (int b = 0; b <= a; ++b)
        values[hess_slot_[static_cast<size_t>((i * kLocals + a) * kLocals + b)]] += 0.5 * (h[a][b] + h[b][a]);
  }
}

OcpCheck OcpNlp::check(const std::vector<double>& z, double tolerance) const {
  OcpCheck c;
  const int m = n_ + 1;
  const double* x = z.data();
  const double* u = z.data() + control_index(0, 0);
  const double tf = z[static_cast<size_t>(tf_index())];
  for (int k = 0; k < 6; ++k) c.start = worse(c.start, std::fabs(x[k] - c_.sc.start[k]));
  for (int k = 0; k < 3; ++k) c.goal = worse(c.goal, std::fabs(x[6 * n_ + k] - c_.sc.goal[k]));
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < 6; ++k) {
      const Interval& b = state_interval(spec_.state_bounds, k);
      c.state_bounds = worse(c.state_bounds, outside(x[6 * i + k], b.lo, b.hi));
    }
  c.final_time = outside(tf, spec_.final_time.lo, spec_.final_time.hi);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < obstacles(); ++j)
      c.clearance = worse(c.clearance, level_[static_cast<size_t>(j)] -
                                           tg_ocp_node_clearance(&c_.sc.obstacles[j], x + 6 * i,
                                                                 grid_.nodes[static_cast<size_t>(i)], tf, nullptr,
                                                                 nullptr));
  c.clearance = worse(c.clearance, 0.0);
  const tg_vehicle veh = ocp_runtime_vehicle(spec_);
  for (int i = 0; i < m; ++i) {
    double g[6];
    tg_ocp_node_control_rows(&prm_, x + 6 * i, u + 3 * i, g, nullptr, nullptr);
    for (double r : g) c.control = worse(c.control, r);
    double orig[3];
    if (tg_recover_node_controls(&veh, x[6 * i + TG_OCP_V], x[6 * i + TG_OCP_GAMMA], u + 3 * i, orig) !=
        TG_RECOVER_OK) {
      c.recovery = kInf;
      continue;
    }
    c.recovery = worse(c.recovery, outside(orig[0], spec_.control_bounds.thrust.lo, spec_.control_bounds.thrust.hi));
    c.recovery = worse(c.recovery, outside(orig[1], spec_.control_bounds.bank.lo, spec_.control_bounds.bank.hi));
    c.recovery = worse(c.recovery, outside(orig[2], spec_.control_bounds.alpha.lo, spec_.control_bounds.alpha.hi));
  }
  c.control = worse(c.control, 0.0);
  std::vector<double> defect(static_cast<size_t>(6 * m));
  tg_ocp_defects(&grid_view_, x, u, tf, defect.data());
  for (double d : defect) c.defect_max = worse(c.defect_max, std::fabs(d));
  c.cost = tg_ocp_cost(&grid_view_, &weights_, &c_.sc, x, tf, nullptr, nullptr);
  c.feasible = c.max_violation() <= tolerance && c.defect_max <= spec_.scp.defect_tolerance && std::isfinite(c.cost);
  return c;
}

}  // namespace trajgen::ipopt
