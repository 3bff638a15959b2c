#include "verify/verifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "verify/flight_model.hpp"
#include "verify/kinematics.hpp"
#include "verify/path_clearance.hpp"
#include "verify/point_clearance.hpp"

namespace trajgen {

const std::vector<std::string>& VerifyReport::check_names() {
  static const std::vector<std::string> names = {
      "structure", "start", "goal", "clearance", "segment_clearance", "spacing",
      "x_bound", "y_bound", "z_bound", "v_bound", "gamma_bound",
      "a_bound", "omega_gamma_bound", "omega_psi_bound",
      "alpha_bound", "bank_bound", "thrust_bound",
      "file_t", "file_v", "file_gamma", "file_psi",
      "file_a", "file_omega_gamma", "file_omega_psi"};
  return names;
}

bool VerifyReport::is_original_control_check(const std::string& check) {
  return check == "alpha_bound" || check == "bank_bound" || check == "thrust_bound";
}

const CheckSummary& VerifyReport::summary_of(const std::string& check) const {
  for (const auto& s : summary)
    if (s.check == check) return s;
  static const CheckSummary none;
  return none;
}

namespace {

constexpr double kTol = 1e-6;  // formats.md

std::array<double, 3> position(const TrajectoryPoint& p) { return {p.x, p.y, p.z}; }

void check_clearance(const Spec& spec, const Scenario& sc, const Trajectory& tr,
                     const Kinematics& k, Ledger& ledger, VerifyReport& report) {
  std::vector<std::array<double, 3>> positions;
  for (const auto& p : tr.points) positions.push_back(position(p));
  const int n_total = static_cast<int>(tr.points.size());
  const ClosestApproach c = check_point_clearance(sc, positions, k.t, 1, n_total - 2, spec.clearance, spec.standoff,
                                                  kTol, "P_", "eps_s", ledger);
  report.min_clearance_margin = c.margin;
  report.min_clearance_point = c.point;
  report.min_clearance_obstacle = c.obstacle;
}

// Clearance along the straight segments 1 ... N+1 (ends included), at each
// sample's own time: dense sampling plus golden-section refinement, after a
// screen that skips (segment, obstacle) pairs proven far.
void check_segment_clearance(const Spec& spec, const Scenario& sc, const Trajectory& tr,
                             const Kinematics& k, Ledger& ledger, VerifyReport& report) {
  const int n_total = static_cast<int>(tr.points.size());
  const double inf = std::numeric_limits<double>::infinity();
  double computed_min = inf;
  for (int i = 1; i < n_total; ++i) {
    const SegmentKinematics& seg = k.segment[i];
    if (!seg.defined) continue;  // a structure violation already
    const StraightSegment s{position(tr.points[i - 1]), position(tr.points[i]), k.t[i - 1], seg.dt,
                            k.v[i - 1], k.v[i]};
    const Box box = segment_box(s);
    for (size_t j = 0; j < sc.obstacles.size(); ++j) {
      const Obstacle& o = sc.obstacles[j];
      const int jj = static_cast<int>(j);
      ++report.segment_pairs;
      const double level = clearance_level(o, spec.clearance, spec.standoff);
      if (screen_far(o, box, s.t0, s.t0 + s.dt, level + kSegmentScreenMargin)) {
        ++report.segment_pairs_screened;
        ledger.record("segment_clearance", -kSegmentScreenMargin, kTol, i, jj, "");
        continue;
      }
      const SegmentMinimum m = segment_minimum(s, o);
      const double margin = m.h - level;
      if (!std::isnan(computed_min) && !(margin >= computed_min)) {  // a NaN wins and stays: it must show
        computed_min = margin;
        report.min_segment_segment = i;
        report.min_segment_obstacle = jj;
        report.min_segment_time = m.t;
      }
      const std::string detail =
          std::isnan(margin)
              ? fmt::format("segment {} (P_{} to P_{}): h of obstacle {} could not be evaluated", i, i - 1, i, j)
              : fmt::format("segment {} (P_{} to P_{}) passes {} obstacle {} at t = {:.6g} s, arc fraction {:.4f}, "
                            "({:.6g}, {:.6g}, {:.6g}): h - eps_s = {:.6g}",
                            i, i - 1, i, m.h <= 0 ? "through" : "too close to", j, m.t, m.tau, m.position[0],
                            m.position[1], m.position[2], margin);
      if (ledger.record("segment_clearance", -margin, kTol, i, jj, detail)) {
        Violation& v = report.violations.back();
        v.located = true;
        v.position = m.position;
        v.time = m.t;
      }
    }
  }
  // Screened pairs are only known to be above the screen's margin.
  report.min_segment_exact = report.segment_pairs_screened == 0 || computed_min <= kSegmentScreenMargin ||
                             std::isnan(computed_min);
  report.min_segment_margin = report.min_segment_exact ? computed_min : std::min(computed_min, kSegmentScreenMargin);
  if (!report.min_segment_exact) report.min_segment_segment = report.min_segment_obstacle = -1;
  if (sc.obstacles.empty()) report.min_segment_margin = 0;
}

double recompute_cost(const Spec& spec, const Scenario& sc, const Trajectory& tr, const Kinematics& k) {
  const auto& w = spec.weights;
  const int n_total = static_cast<int>(tr.points.size());
  double cost = 0;
  for (int i = 1; i <= n_total - 2; ++i) {
    const auto& p = tr.points[i];
    cost += w.beta * (p.y - sc.y_ref) * (p.y - sc.y_ref) + w.eta * (p.z - sc.z_ref) * (p.z - sc.z_ref);
    for (const Obstacle& o : sc.obstacles) {
      const double h = obstacle_log_distance(o, obstacle_center(o, k.t[i]), position(p));
      cost += w.robustness * (std::exp(std::exp(-h)) - 1.0);
    }
  }
  for (int i = 1; i < n_total; ++i) cost += w.kappa * k.segment[i].ds * k.segment[i].ds;
  return cost;
}

}  // namespace

VerifyReport verify_trajectory(const Spec& spec, const Scenario& sc, const Trajectory& tr) {
  VerifyReport report;
  Ledger ledger(report.summary, report.violations, VerifyReport::check_names(), kTol);
  report.claimed_status = tr.status;
  report.obstacles = static_cast<int>(sc.obstacles.size());
  const int n_total = static_cast<int>(tr.points.size());
  report.points = std::max(0, n_total - 2);

  // Structure: enough points, the spec's N, finite numbers.
  ledger.record("structure", n_total >= 2 ? 0.0 : 1.0, 0.0, -1, -1,
                fmt::format("{} points; at least start and goal are needed", n_total));
  if (n_total < 2) { report.feasible = false; return report; }
  ledger.record("structure", n_total == spec.points + 2 ? 0.0 : 1.0, 0.0, -1, -1,
                fmt::format("{} points, the spec's N = {} needs {}", n_total, spec.points, spec.points + 2));
  bool finite = true;
  for (int i = 0; i < n_total; ++i) {
    const auto& p = tr.points[i];
    const bool ok = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.v);
    finite = finite && ok;
    ledger.record("structure", ok ? 0.0 : 1.0, 0.0, i, -1, fmt::format("P_{} has a non-finite x, y, z or v", i));
  }
  if (!finite) { report.feasible = false; return report; }

  const Kinematics k = recompute_kinematics(tr, sc);
  report.t = k.t;
  for (int i = 1; i < n_total; ++i)
    ledger.record("structure", k.segment[i].defined ? 0.0 : 1.0, 0.0, i, -1,
                  fmt::format("segment {} has zero length or zero speed", i));

  // Start and goal.
  const auto& p0 = tr.points.front();
  const auto& pg = tr.points.back();
  const std::pair<double, double> start[] = {{p0.x, sc.x0}, {p0.y, sc.y0}, {p0.z, sc.z0}, {p0.v, sc.v0}};
  const char* start_names[] = {"x", "y", "z", "v"};
  for (int c = 0; c < 4; ++c)
    ledger.record("start", std::fabs(start[c].first - start[c].second), kTol, 0, -1,
                  fmt::format("P_0.{} = {}, the scenario starts at {}", start_names[c], start[c].first, start[c].second));
  const std::pair<double, double> goal[] = {{pg.x, sc.xg}, {pg.y, sc.yg}, {pg.z, sc.zg}};
  for (int c = 0; c < 3; ++c)
    ledger.record("goal", std::fabs(goal[c].first - goal[c].second), kTol, n_total - 1, -1,
                  fmt::format("P_{}.{} = {}, the scenario's goal is {}", n_total - 1, start_names[c],
                              goal[c].first, goal[c].second));

  check_clearance(spec, sc, tr, k, ledger, report);
  check_segment_clearance(spec, sc, tr, k, ledger, report);

  // Equal spacing (Eq. 20), relative.
  for (int i = 1; i + 1 < n_total; ++i) {
    const double a = k.segment[i].ds * k.segment[i].ds, b = k.segment[i + 1].ds * k.segment[i + 1].ds;
    const double rel = std::fabs(b - a) / std::max({a, b, std::numeric_limits<double>::min()});
    ledger.record("spacing", rel, kTol, i, -1,
                  fmt::format("segments {} and {} have lengths {:.9g} and {:.9g} (relative difference of squares {:.3g})",
                              i, i + 1, k.segment[i].ds, k.segment[i + 1].ds, rel));
  }

  // State bounds at P_1 ... P_N; gamma at segments 1 ... N+1.
  const auto& sb = spec.state_bounds;
  for (int i = 1; i + 1 < n_total; ++i) {
    const auto& p = tr.points[i];
    ledger.bound("x_bound", i, p.x, sb.x, "x");
    ledger.bound("y_bound", i, p.y, sb.y, "y");
    ledger.bound("z_bound", i, p.z, sb.z, "z");
    ledger.bound("v_bound", i, p.v, sb.v, "v");
  }
  const FlightModel model(spec);
  std::vector<OriginalControls> recovered(n_total);  // [i] = segment i
  std::vector<char> recovered_ok(n_total, 0);
  bool recovery_ok = true;
  for (int i = 1; i < n_total; ++i) {
    const SegmentKinematics& s = k.segment[i];
    if (!s.defined) { recovery_ok = false; continue; }
    ledger.bound("gamma_bound", i, s.gamma, sb.gamma, "gamma");
    // Table 4 at the segment's end state (problem.md choice).
    const Table4Bounds b = model.table4(k.v[i], s.gamma);
    ledger.bound("a_bound", i, s.a, b.a, "a");
    ledger.bound("omega_gamma_bound", i, s.omega_gamma, b.omega_gamma, "omega_gamma");
    ledger.bound("omega_psi_bound", i, s.omega_psi, b.omega_psi, "omega_psi");
    // Eq. 9 at the segment's midpoint state (docs/control_bounds.md).
    recovered_ok[i] = model.invert(s.v_mid, s.gamma_mid, {s.a, s.omega_gamma, s.omega_psi}, recovered[i]);
    if (!recovered_ok[i]) {
      recovery_ok = false;
      report.notes.push_back(fmt::format("segment {}: Eq. 9 has no solution for its controls", i));
    }
  }

  // Original controls: the ones the checker recovers itself (Eq. 9 at each
  // segment's midpoint state, with K = 1/(pi A e) from the spec) are judged
  // against the control bounds; point i carries segment i+1's, the last
  // point repeats segment N+1's. The file's own thrust, bank and alpha do not
  // decide the verdict: formats.md's "feasible" is about the points' x, y, z,
  // v, and a file written with another K (the paper's rounded 0.045) or
  // another inversion would be refuted by its rounding alone.
  const auto& cb = spec.control_bounds;
  double file_control_gap = 0;
  int file_control_gap_point = -1;
  for (int i = 0; i < n_total; ++i) {
    const int seg = std::min(i + 1, n_total - 1);
    const SegmentKinematics& s = k.segment[seg];
    if (!s.defined) continue;  // a structure violation already
    const OriginalControls& u = recovered[seg];
    const bool ok = recovered_ok[seg];
    ledger.bound("alpha_bound", i, ok ? u.alpha : NAN, cb.alpha, "recovered alpha");
    ledger.bound("bank_bound", i, ok ? u.bank : NAN, cb.bank, "recovered bank");
    ledger.bound("thrust_bound", i, ok ? u.thrust : NAN, cb.thrust, "recovered thrust");
    // How far the file's controls are from flying the segment (a note only).
    const auto& p = tr.points[i];
    const SimplifiedControls m = model.simplified(s.v_mid, s.gamma_mid, {p.thrust, p.bank, p.alpha});
    const double err = std::max({std::fabs(m.a - s.a), std::fabs(m.omega_gamma - s.omega_gamma),
                                 std::fabs(m.omega_psi - s.omega_psi)});
    if (!(err <= file_control_gap)) {
      file_control_gap = std::isnan(err) ? INFINITY : err;
      file_control_gap_point = i;
    }
  }
  if (file_control_gap > kTol)
    report.notes.push_back(fmt::format("the file's own thrust, bank, alpha do not fly its segments exactly: at P_{} "
                                       "Eq. 9 gives (a, wg, wp) off by {:.3g} (the checker judges the controls it "
                                       "recovers itself)", file_control_gap_point, file_control_gap));

  // What the file says of the recomputed quantities (Eqs. 12-18) must agree.
  for (int i = 0; i < n_total; ++i) {
    const auto& p = tr.points[i];
    const int seg = std::min(i + 1, n_total - 1);
    const SegmentKinematics& s = k.segment[seg];
    ledger.agree("file_t", i, p.t, k.t[i], "t");
    if (i == n_total - 1) ledger.agree("file_v", i, p.v, k.v[i], "v (v_{N+1} := v_N)");
    ledger.agree("file_gamma", i, p.gamma, k.gamma[i], "gamma");
    // Headings +pi and -pi are the same.
    ledger.agree("file_psi", i, k.psi[i] + wrap_to_pi(p.psi - k.psi[i]), k.psi[i], "psi");
    ledger.agree("file_a", i, p.a, s.a, "a");
    ledger.agree("file_omega_gamma", i, p.omega_gamma, s.omega_gamma, "omega_gamma");
    ledger.agree("file_omega_psi", i, p.omega_psi, s.omega_psi, "omega_psi");
  }

  report.recomputed_cost = recompute_cost(spec, sc, tr, k);
  if (!(std::fabs(report.recomputed_cost - tr.cost) <= kTol * std::max(1.0, std::fabs(report.recomputed_cost))))
    report.notes.push_back(fmt::format("the file's cost {} differs from the recomputed J_G {}", tr.cost,
                                       report.recomputed_cost));
  // Eq. 21 covers P_1 ... P_N only; a moving obstacle may still be at the
  // goal when the vehicle arrives there.
  for (size_t j = 0; j < sc.obstacles.size(); ++j) {
    const Obstacle& o = sc.obstacles[j];
    const double h = obstacle_log_distance(o, obstacle_center(o, k.t.back()), position(pg));
    const double level = clearance_level(o, spec.clearance, spec.standoff);
    if (h - level < -kTol)
      report.notes.push_back(fmt::format("at the goal (t = {:.6g} s) obstacle {} is within the clearance: "
                                         "h - eps_s = {:.4g} (Eq. 21 covers P_1 ... P_N only; the goal is "
                                         "the end of segment {}, judged by segment_clearance)",
                                         k.t.back(), j, h - level, n_total - 1));
  }

  // Integrating over absurd times would only burn the step budget.
  const bool times_sane = std::isfinite(k.t.back()) && k.t.back() < 1e6;
  if (recovery_ok && times_sane) {
    FlightPlan plan;
    plan.t = k.t;
    for (const auto& p : tr.points) plan.position.push_back(position(p));
    // Each segment flown with its recovered controls held constant (problem.md Sec. 5).
    plan.controls = [&recovered](int segment, double) { return recovered[segment]; };
    fly_plan(model, sc, spec.clearance, plan, report.flyability, report.flown);
    if (!report.flyability.integration_ok)
      report.notes.push_back("flyability: the integration of Eq. 1 broke down");
  }

  report.feasible = report.violations.empty();
  report.points_feasible = std::all_of(report.violations.begin(), report.violations.end(),
                                       [](const Violation& v) { return VerifyReport::is_segment_check(v.check); });
  report.geometric_feasible = std::all_of(report.violations.begin(), report.violations.end(), [](const Violation& v) {
    return VerifyReport::is_original_control_check(v.check) || VerifyReport::is_segment_check(v.check);
  });
  if (tr.status == "feasible" && !report.points_feasible)
    report.notes.push_back("the file claims \"feasible\"; the claim is refuted");
  else if (tr.status == "feasible" && !report.feasible)
    report.notes.push_back("the file claims \"feasible\": every check at the points holds, the segments do not "
                           "(segment_clearance)");
  if (tr.status != "feasible" && report.feasible)
    report.notes.push_back(fmt::format("the file says \"{}\", yet every check holds", tr.status));
  return report;
}

}  // namespace trajgen
