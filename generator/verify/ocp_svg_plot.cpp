#include "verify/ocp_svg_plot.hpp"

#include <limits>
#include <fmt/format.h>

#include "spec/output_file.hpp"
#include "verify/kinematics.hpp"
#include "verify/svg_plot.hpp"

namespace trajgen {

namespace {

// The nodes joined by straight lines, at the node times (only for where the
// vehicle is drawn when it meets a moving obstacle).
std::array<double, 3> node_polyline_at(const OcpTrajectory& tr, const std::vector<double>& t, double time) {
  for (size_t i = 1; i < t.size(); ++i) {
    if (time > t[i] && i + 1 < t.size()) continue;
    const double span = t[i] - t[i - 1];
    const double s = span > 0 ? std::min(1.0, std::max(0.0, (time - t[i - 1]) / span)) : 1.0;
    const OcpNode &a = tr.nodes[i - 1], &b = tr.nodes[i];
    return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
  }
  return {tr.nodes.front().x, tr.nodes.front().y, tr.nodes.front().z};
}

}  // namespace

std::string render_ocp_svg_plot(const OcpSpec& spec, const Scenario& sc, const OcpTrajectory& tr,
                                const OcpVerifyReport& r) {
  PlotPlan plan;
  for (const OcpNode& n : tr.nodes) plan.points.push_back({n.x, n.y, n.z});
  plan.t_end = r.t.empty() ? 0.0 : r.t.back();
  plan.position_at = [&](double time) { return node_polyline_at(tr, r.t, time); };
  plan.closest_approach_time = [&](const Obstacle& o) {
    double best_h = std::numeric_limits<double>::infinity(), best_t = 0;
    for (size_t i = 1; i < r.t.size(); ++i)
      for (int s = 0; s <= 32; ++s) {
        const double time = r.t[i - 1] + (r.t[i] - r.t[i - 1]) * s / 32.0;
        const double h = obstacle_log_distance(o, obstacle_center(o, time), node_polyline_at(tr, r.t, time));
        if (h < best_h) { best_h = h; best_t = time; }
      }
    return best_t;
  };
  plan.state_bounds = spec.state_bounds;
  plan.clearance = spec.clearance;
  plan.flown = &r.flown;
  for (const auto& v : r.violations)
    if (v.check == "clearance") plan.clearance_violations.push_back(v.point);
  plan.points_label = "LGL nodes (joined in order)";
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
