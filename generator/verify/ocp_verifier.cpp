#include "verify/ocp_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "ocp/lgl.hpp"
#include "spec/ocp_geometric_view.hpp"
#include "verify/kinematics.hpp"
#include "verify/point_clearance.hpp"

namespace trajgen {

namespace {
constexpr double kTol = 1e-6;  // formats.md
constexpr int kStates = 6;
}  // namespace

const std::vector<std::string>& OcpVerifyReport::check_names() {
  static const std::vector<std::string> names = {
      "final_time", "node_times", "start", "goal", "clearance", "defects",
      "x_bound", "y_bound", "z_bound", "v_bound", "gamma_bound", "psi_bound",
      "a_bound", "omega_gamma_bound", "omega_psi_bound",
      "thrust_bound", "alpha_bound", "bank_bound"};
  return names;
}

const CheckSummary& OcpVerifyReport::summary_of(const std::string& check) const {
  for (const auto& s : summary)
    if (s.check == check) return s;
  static const CheckSummary none;
  return none;
}

std::string OcpVerifyReport::verdict() const {
  if (feasible) return "feasible";
  return claimed_status == "feasible" ? "refuted" : "infeasible";
}

const char* ocp_state_name(int k) {
  static const char* const names[kStates] = {"x", "y", "z", "v", "gamma", "psi"};
  return k >= 0 && k < kStates ? names[k] : "?";
}

namespace {

using State = std::array<long double, kStates>;

State state_of(const OcpNode& n) { return {n.x, n.y, n.z, n.v, n.gamma, n.psi}; }

// Eq. 8, in long double.
State simplified_dynamics(const OcpNode& n) {
  const long double v = n.v, g = n.gamma, p = n.psi;
  return {v * std::cos(p) * std::cos(g), v * std::sin(p) * std::cos(g), v * std::sin(g),
          static_cast<long double>(n.a), static_cast<long double>(n.omega_gamma),
          static_cast<long double>(n.omega_psi)};
}

std::array<double, 3> position_of(const OcpNode& n) { return {n.x, n.y, n.z}; }

// Every defect D X - (t_f/2) f(X, U) at every node and state, to the ledger.
void check_defects(const OcpSpec& spec, const ocp::LglGrid& grid, const OcpTrajectory& tr, Ledger& ledger,
                   OcpVerifyReport& r) {
  const int n = spec.nodes;
  const long double half_tf = 0.5L * static_cast<long double>(tr.final_time);
  for (int i = 0; i <= n; ++i) {
    const State f = simplified_dynamics(tr.nodes[i]);
    for (int k = 0; k < kStates; ++k) {
      long double dx = 0;
      for (int j = 0; j <= n; ++j) dx += static_cast<long double>(grid.D(i, j)) * state_of(tr.nodes[j])[k];
      const double defect = static_cast<double>(std::fabs(dx - half_tf * f[k]));
      if (!(defect <= r.defect_max)) {
        r.defect_max = defect;
        r.defect_max_node = i;
        r.defect_max_state = k;
      }
      ledger.record("defects", defect, spec.scp.defect_tolerance, i, -1,
                    fmt::format("node {}, state {}: |sum_j D_ij X_j - (t_f/2) f| = {:.3g} > defect_tolerance {:g}",
                                i, ocp_state_name(k), defect, spec.scp.defect_tolerance));
    }
  }
}

void check_clearance(const OcpSpec& spec, const Scenario& sc, const OcpTrajectory& tr, Ledger& ledger,
                     OcpVerifyReport& r) {
  std::vector<std::array<double, 3>> positions;
  for (const OcpNode& p : tr.nodes) positions.push_back(position_of(p));
  const ClosestApproach c = check_point_clearance(sc, positions, r.t, 0, spec.nodes, spec.clearance, spec.standoff,
                                                  kTol, "node ", "level", ledger);
  r.min_clearance_margin = c.margin;
  r.min_clearance_node = c.point;
  r.min_clearance_obstacle = c.obstacle;
}

// Eq. 3 by LGL quadrature: (t_f/2) sum_i w_i L(X_i, t_i), the robustness
// term as problem.md writes it, w (exp(exp(-h)) - 1) (+inf deep inside a body).
double recompute_cost(const OcpSpec& spec, const ocp::LglGrid& grid, const Scenario& sc, const OcpTrajectory& tr,
                      const std::vector<double>& t) {
  const auto& w = spec.weights;
  long double sum = 0;
  for (int i = 0; i <= spec.nodes; ++i) {
    const OcpNode& p = tr.nodes[i];
    const long double dy = static_cast<long double>(p.y) - sc.y_ref, dz = static_cast<long double>(p.z) - sc.z_ref;
    long double l = w.beta * dy * dy + w.eta * dz * dz;
    for (const Obstacle& o : sc.obstacles) {
      const long double h = obstacle_log_distance(o, obstacle_center(o, t[i]), position_of(p));
      l += w.robustness * std::expm1(std::exp(-h));
    }
    sum += static_cast<long double>(grid.weights[i]) * l;
  }
  return static_cast<double>(0.5L * static_cast<long double>(tr.final_time) * sum);
}

// The node control rows: Table 4 on U_i at (v_i, gamma_i), and the original
// controls the checker recovers from U_i there (Eq. 9) within their bounds:
// the exact thrust 0 <= T <= T_max, alpha and bank.
void check_controls(const OcpSpec& spec, const FlightModel& model, const OcpTrajectory& tr, Ledger& ledger,
                    OcpVerifyReport& r) {
  const auto& cb = spec.control_bounds;
  r.recovered.assign(spec.nodes + 1, {});
  r.recovered_ok.assign(spec.nodes + 1, 0);
  double file_gap = 0;
  int file_gap_node = -1;
  for (int i = 0; i <= spec.nodes; ++i) {
    const OcpNode& p = tr.nodes[i];
    const Table4Bounds b = model.table4(p.v, p.gamma);
    ledger.bound("a_bound", i, p.a, b.a, "a");
    ledger.bound("omega_gamma_bound", i, p.omega_gamma, b.omega_gamma, "omega_gamma");
    ledger.bound("omega_psi_bound", i, p.omega_psi, b.omega_psi, "omega_psi");
    OriginalControls& u = r.recovered[i];
    const bool ok = model.invert(p.v, p.gamma, {p.a, p.omega_gamma, p.omega_psi}, u);
    r.recovered_ok[i] = ok;
    if (!ok) r.notes.push_back(fmt::format("node {}: Eq. 9 has no solution for its controls U_i", i));
    ledger.bound("thrust_bound", i, ok ? u.thrust : NAN, cb.thrust, "recovered thrust");
    ledger.bound("alpha_bound", i, ok ? u.alpha : NAN, cb.alpha, "recovered alpha");
    ledger.bound("bank_bound", i, ok ? u.bank : NAN, cb.bank, "recovered bank");
    if (!ok) continue;
    const double gap = std::max({std::fabs(p.thrust - u.thrust), std::fabs(p.bank - u.bank),
                                 std::fabs(p.alpha - u.alpha)});
    if (gap > file_gap) { file_gap = gap; file_gap_node = i; }
  }
  // The file's own thrust, bank, alpha do not decide the verdict (as in the
  // geometric check): the checker judges the controls it recovers itself.
  if (file_gap > kTol)
    r.notes.push_back(fmt::format("the file's thrust, bank, alpha differ from those the checker recovers from "
                                  "(v_i, gamma_i, U_i) by Eq. 9: by up to {:.3g} at node {}", file_gap, file_gap_node));
}

// The original controls at time t of the flight: Eq. 9 inverted at the
// collocation polynomial's (v, gamma) and (a, omega_gamma, omega_psi) there,
// the degree-N Lagrange interpolant through the nodes (the pseudospectral
// solution's own representation between nodes). At a node they are the
// recovered controls; where Eq. 9 has no solution they are NaN, which ends
// the integration, and *failed_at (if still NaN) gets t.
OriginalControls polynomial_controls(const ocp::LglGrid& grid, const FlightModel& model, const OcpTrajectory& tr,
                                     double time, double* failed_at) {
  const double tau = 2.0 * time / tr.final_time - 1.0;
  const std::vector<long double> l = ocp::lagrange_cardinals(grid, std::clamp(tau, -1.0, 1.0));
  long double v = 0, gamma = 0, a = 0, og = 0, op = 0;
  for (std::size_t j = 0; j < l.size(); ++j) {
    const OcpNode& p = tr.nodes[j];
    v += l[j] * p.v;
    gamma += l[j] * p.gamma;
    a += l[j] * p.a;
    og += l[j] * p.omega_gamma;
    op += l[j] * p.omega_psi;
  }
  OriginalControls u;
  if (model.invert(static_cast<double>(v), static_cast<double>(gamma),
                   {static_cast<double>(a), static_cast<double>(og), static_cast<double>(op)}, u))
    return u;
  if (std::isnan(*failed_at)) *failed_at = time;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan};
}

void note_claims(const OcpTrajectory& tr, OcpVerifyReport& r) {
  const auto differs = [](double file, double ours) {
    return !(std::fabs(file - ours) <= kTol * std::max(1.0, std::fabs(ours)));
  };
  if (differs(tr.cost_eq3, r.recomputed_cost_eq3))
    r.notes.push_back(fmt::format("the file's cost_eq3 {} differs from the recomputed Eq. 3 {}", tr.cost_eq3,
                                  r.recomputed_cost_eq3));
  if (differs(tr.cost, tr.cost_eq3))
    r.notes.push_back(fmt::format("the file's cost {} and cost_eq3 {} differ (they are the same number)", tr.cost,
                                  tr.cost_eq3));
  // Agreement to a thousandth of the tolerance: rounding, not a different D.
  if (!(std::fabs(tr.defect_max - r.defect_max) <= 1e-3 * r.defect_tolerance + 1e-6 * r.defect_max))
    r.notes.push_back(fmt::format("the file's defect_max {:.6g} differs from the recomputed {:.6g}", tr.defect_max,
                                  r.defect_max));
}

}  // namespace

OcpVerifyReport verify_ocp_trajectory(const OcpSpec& spec, const Scenario& sc, const OcpTrajectory& tr) {
  OcpVerifyReport r;
  Ledger ledger(r.summary, r.violations, OcpVerifyReport::check_names(), kTol);
  r.claimed_status = tr.status;
  r.approach = tr.approach;
  r.nodes = spec.nodes;
  r.obstacles = static_cast<int>(sc.obstacles.size());
  r.defect_tolerance = spec.scp.defect_tolerance;
  r.final_time = tr.final_time;
  if (tr.nodes.size() != static_cast<size_t>(spec.nodes) + 1)  // the reader refuses such a file
    throw InputError(fmt::format("points: {} rows, the spec's N = {} needs {}", tr.nodes.size(), spec.nodes,
                                 spec.nodes + 1));
  const ocp::LglGrid grid = ocp::lgl_grid(spec.nodes);

  // Times: t_f within final_time, t_i = t_f (tau_i + 1)/2.
  ledger.bound("final_time", -1, tr.final_time, spec.final_time, "t_f");
  r.t.resize(spec.nodes + 1);
  for (int i = 0; i <= spec.nodes; ++i) {
    r.t[i] = static_cast<double>(static_cast<long double>(tr.final_time) * (grid.nodes[i] + 1.0L) / 2.0L);
    ledger.agree("node_times", i, tr.nodes[i].t, r.t[i], "t (t_f (tau_i + 1)/2)");
  }

  // Boundary conditions: X_0 = the start state; node N's position = the goal.
  const OcpNode& first = tr.nodes.front();
  const double start[kStates] = {sc.x0, sc.y0, sc.z0, sc.v0, sc.gamma0, sc.psi0};
  const double node0[kStates] = {first.x, first.y, first.z, first.v, first.gamma, first.psi};
  for (int k = 0; k < kStates; ++k) {
    // Headings +pi and -pi are the same.
    const double diff = k == 5 ? wrap_to_pi(node0[k] - start[k]) : node0[k] - start[k];
    ledger.record("start", std::fabs(diff), kTol, 0, -1,
                  fmt::format("node 0 {} = {}, the scenario starts at {}", ocp_state_name(k), node0[k], start[k]));
  }
  const OcpNode& last = tr.nodes.back();
  const double goal[3] = {sc.xg, sc.yg, sc.zg}, end[3] = {last.x, last.y, last.z};
  for (int k = 0; k < 3; ++k)
    ledger.record("goal", std::fabs(end[k] - goal[k]), kTol, spec.nodes, -1,
                  fmt::format("node {} {} = {}, the scenario's goal is {}", spec.nodes, ocp_state_name(k), end[k],
                              goal[k]));

  // State bounds at every node.
  const auto& sb = spec.state_bounds;
  for (int i = 0; i <= spec.nodes; ++i) {
    const OcpNode& p = tr.nodes[i];
    ledger.bound("x_bound", i, p.x, sb.x, "x");
    ledger.bound("y_bound", i, p.y, sb.y, "y");
    ledger.bound("z_bound", i, p.z, sb.z, "z");
    ledger.bound("v_bound", i, p.v, sb.v, "v");
    ledger.bound("gamma_bound", i, p.gamma, sb.gamma, "gamma");
    ledger.bound("psi_bound", i, p.psi, sb.psi, "psi");
  }

  const FlightModel model(geometric_view(spec));
  check_controls(spec, model, tr, ledger, r);
  check_clearance(spec, sc, tr, ledger, r);
  check_defects(spec, grid, tr, ledger, r);
  r.recomputed_cost_eq3 = recompute_cost(spec, grid, sc, tr, r.t);
  note_claims(tr, r);

  // The flown path, beside the verdict: Eq. 1 from the start state under
  // the controls of the collocation polynomial.
  const bool recovered = std::all_of(r.recovered_ok.begin(), r.recovered_ok.end(), [](char ok) { return ok != 0; });
  // Integrating over absurd times would only burn the step budget.
  if (recovered && tr.final_time <= kMaxFinalTime) {
    FlightPlan plan;
    plan.t = r.t;
    for (const OcpNode& p : tr.nodes) plan.position.push_back(position_of(p));
    double failed_at = std::numeric_limits<double>::quiet_NaN();
    plan.controls = [&](int, double time) { return polynomial_controls(grid, model, tr, time, &failed_at); };
    fly_plan(model, sc, spec.clearance, plan, r.flyability, r.flown);
    if (!std::isnan(failed_at))
      r.notes.push_back(fmt::format("flyability: Eq. 9 has no solution for the interpolated controls at t = {:g} s; "
                                    "the flight stops there",
                                    failed_at));
    else if (!r.flyability.integration_ok)
      r.notes.push_back("flyability: the integration of Eq. 1 broke down");
  } else {
    r.notes.push_back(recovered ? fmt::format("flyability: not computed (t_f = {:g} s is beyond {:g} s)",
                                              tr.final_time, kMaxFinalTime)
                                : "flyability: not computed (the controls of some node could not be recovered)");
  }

  r.feasible = r.violations.empty();
  if (tr.status == "feasible" && !r.feasible) r.notes.push_back("the file claims \"feasible\"; the claim is refuted");
  if (tr.status != "feasible" && r.feasible)
    r.notes.push_back(fmt::format("the file says \"{}\", yet every check holds", tr.status));
  return r;
}

}  // namespace trajgen
