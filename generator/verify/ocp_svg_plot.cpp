#include "verify/ocp_svg_plot.hpp"

#include <algorithm>
#include <limits>
#include <fmt/format.h>

#include "ocp/lgl.hpp"

#include "spec/output_file.hpp"
#include "verify/kinematics.hpp"
#include "verify/svg_plot.hpp"

namespace trajgen {

namespace {

// The planned position at time t: the collocation polynomial through the
// nodes (the path the transcription represents; docs/verification.md).
std::array<double, 3> polynomial_at(const ocp::LglGrid& grid, const OcpTrajectory& tr, double time) {
  const double tau = tr.final_time > 0 ? std::clamp(2.0 * time / tr.final_time - 1.0, -1.0, 1.0) : -1.0;
  const std::vector<long double> l = ocp::lagrange_cardinals(grid, tau);
  long double p[3] = {0, 0, 0};
  for (size_t j = 0; j < l.size(); ++j) {
    p[0] += l[j] * tr.nodes[j].x;
    p[1] += l[j] * tr.nodes[j].y;
    p[2] += l[j] * tr.nodes[j].z;
  }
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

}  // namespace

std::string render_ocp_svg_plot(const OcpSpec& spec, const Scenario& sc, const OcpTrajectory& tr,
                                const OcpVerifyReport& r) {
  PlotPlan plan;
  const ocp::LglGrid grid = ocp::lgl_grid(spec.nodes);
  for (const OcpNode& n : tr.nodes) plan.points.push_back({n.x, n.y, n.z});
  // the polynomial drawn through the nodes, 16 pieces per interval
  for (size_t i = 1; i < r.t.size(); ++i)
    for (int s = (i == 1 ? 0 : 1); s <= 16; ++s)
      plan.path.push_back(polynomial_at(grid, tr, r.t[i - 1] + (r.t[i] - r.t[i - 1]) * s / 16.0));
  plan.t_end = r.t.empty() ? 0.0 : r.t.back();
  plan.position_at = [&](double time) { return polynomial_at(grid, tr, time); };
  plan.closest_approach_time = [&](const Obstacle& o) {
    double best_h = std::numeric_limits<double>::infinity(), best_t = 0;
    for (size_t i = 1; i < r.t.size(); ++i)
      for (int s = 0; s <= 32; ++s) {
        const double time = r.t[i - 1] + (r.t[i] - r.t[i - 1]) * s / 32.0;
        const double h = obstacle_log_distance(o, obstacle_center(o, time), polynomial_at(grid, tr, time));
        if (h < best_h) { best_h = h; best_t = time; }
      }
    return best_t;
  };
  plan.state_bounds = spec.state_bounds;
  plan.clearance = spec.clearance;
  plan.flown = &r.flown;
  for (const auto& v : r.violations)
    if (v.check == "clearance") plan.clearance_violations.push_back(v.point);
  plan.points_label = "LGL nodes, polynomial path";
  plan.clearance_violation_label = "node violating clearance";
  plan.title = fmt::format("OCP ({}), N = {}", r.approach, r.nodes);
  plan.verdict = r.feasible ? std::string("verified feasible")
                            : fmt::format("{} ({} violations)", r.verdict() == "refuted" ? "claim REFUTED" : "NOT feasible",
                                          r.violations.size());
  plan.subline = fmt::format("min h - level at nodes = {:.3g}; max |defect| = {:.3g}; t_f = {:.2f} s; Ad = {:.3g} m "
                             "(max {:.3g}); {}; Eq. 3 = {:.6g}; status claimed \"{}\"",
                             r.min_clearance_margin, r.defect_max, r.final_time, r.flyability.mean_deviation,
                             r.flyability.max_deviation,
                             r.flown.computed ? (r.flown.enters ? "flown path enters an obstacle" : "flown path clear")
                                              : "flown path not computed",
                             r.recomputed_cost_eq3, tr.status);
  return render_plan_svg(plan, sc);
}

void write_ocp_svg_plot(const std::string& path, const OcpSpec& spec, const Scenario& sc, const OcpTrajectory& tr,
                        const OcpVerifyReport& r) {
  write_file_atomically(path, render_ocp_svg_plot(spec, sc, tr, r));
}

}  // namespace trajgen
