#include "verify/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <fmt/format.h>

#include "spec/output_file.hpp"
#include "verify/kinematics.hpp"
#include "verify/verifier.hpp"

namespace trajgen {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kColors[] = {"#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                               "#bcbd22", "#17becf", "#ff7f0e", "#2ca02c", "#1f77b4"};

// One panel: a plane (axis u horizontal, axis w vertical) mapped to pixels.
struct Panel {
  int u, w;                 // coordinate indices (0 x, 1 y, 2 z)
  double u_lo, u_hi, w_lo, w_hi;
  double left, top, scale;  // pixels
  std::string id, title, u_label, w_label;
  double px(double value) const { return left + (value - u_lo) * scale; }
  double py(double value) const { return top + (w_hi - value) * scale; }
  double width() const { return (u_hi - u_lo) * scale; }
  double height() const { return (w_hi - w_lo) * scale; }
};

double nice_step(double range) {
  const double raw = range / 8.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

// Outline of the projection of a superellipsoid on the panel's plane at level
// S = level: |du/a_u|^p_u + |dw/a_w|^p_w = level.
std::string superellipse_path(const Panel& p, const Obstacle& o, const std::array<double, 3>& c,
                              double level) {
  std::string d;
  const int samples = 180;
  for (int s = 0; s < samples; ++s) {
    const double th = 2.0 * kPi * s / samples;
    const double cu = std::cos(th), sw = std::sin(th);
    const double du = o.semi_axes[p.u] * std::pow(level, 1.0 / o.exponents[p.u]) *
                      std::copysign(std::pow(std::fabs(cu), 2.0 / o.exponents[p.u]), cu);
    const double dw = o.semi_axes[p.w] * std::pow(level, 1.0 / o.exponents[p.w]) *
                      std::copysign(std::pow(std::fabs(sw), 2.0 / o.exponents[p.w]), sw);
    d += fmt::format("{}{:.2f},{:.2f}", s == 0 ? "M" : " L", p.px(c[p.u] + du), p.py(c[p.w] + dw));
  }
  return d + " Z";
}

// The time at which the vehicle is deepest into (closest to) obstacle o.
double closest_approach_time(const Scenario& sc, const Trajectory& tr, const Kinematics& k,
                             const Obstacle& o) {
  double best_h = std::numeric_limits<double>::infinity(), best_t = 0;
  for (size_t i = 1; i < tr.points.size(); ++i) {
    if (!k.segment[i].defined) continue;
    for (int s = 0; s <= 32; ++s) {
      const double tau = k.segment[i].dt * s / 32.0;
      const double h = obstacle_log_distance(o, obstacle_center(o, k.t[i - 1] + tau),
                                             position_on_segment(tr, k, static_cast<int>(i), tau));
      if (h < best_h) { best_h = h; best_t = k.t[i - 1] + tau; }
    }
  }
  (void)sc;
  return best_t;
}

// Tick values come out of repeated addition: round them, and never print -0.
std::string tick_label(double v, double step) {
  const double r = std::round(v / step) * step;
  return fmt::format("{:g}", std::fabs(r) < 1e-9 * step ? 0.0 : r);
}

// The vehicle's position at time t along the planned segments.
std::array<double, 3> vehicle_at(const Trajectory& tr, const Kinematics& k, double t) {
  for (size_t i = 1; i < tr.points.size(); ++i)
    if (t <= k.t[i] || i + 1 == tr.points.size())
      return position_on_segment(tr, k, static_cast<int>(i), t - k.t[i - 1]);
  return {tr.points.front().x, tr.points.front().y, tr.points.front().z};
}

void axes(std::string& svg, const Panel& p) {
  svg += fmt::format("<g class=\"axes\" font-size=\"11\" fill=\"#333\">\n");
  svg += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
                     "stroke=\"#333\"/>\n", p.left, p.top, p.width(), p.height());
  const double su = nice_step(p.u_hi - p.u_lo), sw = nice_step(p.w_hi - p.w_lo);
  for (double v = std::ceil(p.u_lo / su) * su; v <= p.u_hi + 1e-9; v += su) {
    const double x = p.px(v), y = p.top + p.height();
    svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#333\"/>"
                       "<line x1=\"{0:.2f}\" y1=\"{3:.2f}\" x2=\"{0:.2f}\" y2=\"{1:.2f}\" stroke=\"#eee\"/>"
                       "<text x=\"{0:.2f}\" y=\"{4:.2f}\" text-anchor=\"middle\">{5}</text>\n",
                       x, y, y + 5, p.top, y + 18, tick_label(v, su));
  }
  for (double v = std::ceil(p.w_lo / sw) * sw; v <= p.w_hi + 1e-9; v += sw) {
    const double y = p.py(v);
    svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#333\"/>"
                       "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{3:.2f}\" y2=\"{1:.2f}\" stroke=\"#eee\"/>"
                       "<text x=\"{4:.2f}\" y=\"{5:.2f}\" text-anchor=\"end\">{6}</text>\n",
                       p.left, y, p.left - 5, p.left + p.width(), p.left - 8, y + 4, tick_label(v, sw));
  }
  svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                     p.left + p.width() / 2, p.top + p.height() + 36, p.u_label);
  svg += fmt::format("<text x=\"{0:.2f}\" y=\"{1:.2f}\" text-anchor=\"middle\" font-size=\"13\" "
                     "transform=\"rotate(-90 {0:.2f} {1:.2f})\">{2}</text>\n",
                     p.left - 44, p.top + p.height() / 2, p.w_label);
  svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"14\" font-weight=\"bold\">{}</text>\n",
                     p.left, p.top - 8, p.title);
  svg += "</g>\n";
}

void panel(std::string& svg, const Panel& p, const Scenario& sc, const PlotPlan& plan) {
  axes(svg, p);
  svg += fmt::format("<clipPath id=\"clip-{0}\"><rect x=\"{1:.2f}\" y=\"{2:.2f}\" width=\"{3:.2f}\" "
                     "height=\"{4:.2f}\"/></clipPath>\n<g clip-path=\"url(#clip-{0})\">\n",
                     p.id, p.left, p.top, p.width(), p.height());
  // Reference line.
  const double ref = p.w == 1 ? sc.y_ref : sc.z_ref;
  svg += fmt::format("<line class=\"reference\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" "
                     "stroke=\"#2ca02c\" stroke-width=\"1.5\" stroke-dasharray=\"8 4\"/>\n",
                     p.left, p.py(ref), p.left + p.width(), p.py(ref));
  const double t_end = plan.t_end;
  const double margin_level = std::exp(plan.clearance);
  for (size_t j = 0; j < sc.obstacles.size(); ++j) {
    const Obstacle& o = sc.obstacles[j];
    const char* color = kColors[j % 10];
    const double t_pass = o.moving ? plan.closest_approach_time(o) : 0.0;
    const auto c = obstacle_center(o, t_pass);
    if (o.moving) {
      const auto c0 = obstacle_center(o, 0.0), c1 = obstacle_center(o, t_end);
      svg += fmt::format("<path class=\"obstacle-t0\" d=\"{}\" fill=\"{}\" fill-opacity=\"0.08\" "
                         "stroke=\"{}\" stroke-opacity=\"0.3\"/>\n",
                         superellipse_path(p, o, c0, 1.0), color, color);
      svg += fmt::format("<line class=\"track\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" "
                         "stroke=\"{}\" stroke-width=\"1.5\" marker-end=\"url(#arrow)\"/>\n",
                         p.px(c0[p.u]), p.py(c0[p.w]), p.px(c1[p.u]), p.py(c1[p.w]), color);
    }
    svg += fmt::format("<path class=\"obstacle\" d=\"{}\" fill=\"{}\" fill-opacity=\"0.35\" stroke=\"{}\"/>\n",
                       superellipse_path(p, o, c, 1.0), color, color);
    svg += fmt::format("<path class=\"clearance\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-dasharray=\"4 3\"/>\n",
                       superellipse_path(p, o, c, margin_level), color);
    if (o.moving) {
      // Where the vehicle is at that moment, in the obstacle's colour.
      const auto at = plan.position_at(t_pass);
      svg += fmt::format("<rect class=\"encounter\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"11\" height=\"11\" "
                         "fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                         p.px(at[p.u]) - 5.5, p.py(at[p.w]) - 5.5, color);
    }
    const std::string label = o.moving ? fmt::format("{} @ t={:.1f}s", j, t_pass) : fmt::format("{}", j);
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" text-anchor=\"middle\" fill=\"#000\">"
                       "{}</text>\n", p.px(c[p.u]), p.py(c[p.w]) + 4, label);
  }
  // The trajectory and its points.
  std::string line;
  for (const auto& v : plan.path.empty() ? plan.points : plan.path)
    line += fmt::format("{:.2f},{:.2f} ", p.px(v[p.u]), p.py(v[p.w]));
  svg += fmt::format("<polyline class=\"trajectory\" points=\"{}\" fill=\"none\" stroke=\"#1f3fbf\" "
                     "stroke-width=\"2\"/>\n", line);
  // The flown path (Eq. 1 with the recovered controls), over the plan.
  const FlownPath& fp = *plan.flown;
  if (fp.computed && !fp.track.empty()) {
    std::string flown;
    for (const auto& s : fp.track) {
      const double v[3] = {s[1], s[2], s[3]};
      flown += fmt::format("{:.2f},{:.2f} ", p.px(v[p.u]), p.py(v[p.w]));
    }
    svg += fmt::format("<polyline class=\"flown\" points=\"{}\" fill=\"none\" stroke=\"#ff7f0e\" "
                       "stroke-width=\"1.6\" stroke-dasharray=\"5 3\"/>\n", flown);
    if (fp.enters) {
      const auto& m = fp.min_position;
      const double x = p.px(m[p.u]), y = p.py(m[p.w]);
      svg += fmt::format("<path class=\"flown-inside\" d=\"M{:.2f},{:.2f} L{:.2f},{:.2f} L{:.2f},{:.2f} "
                         "L{:.2f},{:.2f} Z\" fill=\"#ff7f0e\" stroke=\"#000\"/>\n",
                         x, y - 7, x + 7, y, x, y + 7, x - 7, y);
    }
  }
  for (size_t i = 0; i < plan.points.size(); ++i) {
    const auto& v = plan.points[i];
    const bool end = i == 0 || i + 1 == plan.points.size();
    svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" fill=\"{}\" stroke=\"#1f3fbf\"/>\n",
                       p.px(v[p.u]), p.py(v[p.w]), end ? 5 : 2.5, end ? "#fff" : "#1f3fbf");
  }
  // Points that break clearance, ringed in red.
  for (int i : plan.clearance_violations) {
    const auto& v = plan.points[i];
    svg += fmt::format("<circle class=\"violation\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"7\" fill=\"none\" "
                       "stroke=\"#e00\" stroke-width=\"2.5\"/>\n", p.px(v[p.u]), p.py(v[p.w]));
  }
  // Where a segment comes closest to an obstacle it cuts, crossed in red.
  for (const auto& at : plan.crossings) {
    const double x = p.px(at[p.u]), y = p.py(at[p.w]);
    svg += fmt::format("<path class=\"segment-violation\" d=\"M{:.2f},{:.2f} L{:.2f},{:.2f} M{:.2f},{:.2f} "
                       "L{:.2f},{:.2f}\" stroke=\"#e00\" stroke-width=\"2.5\"/>\n",
                       x - 5, y - 5, x + 5, y + 5, x - 5, y + 5, x + 5, y - 5);
  }
  svg += "</g>\n";
}

}  // namespace

std::string render_plan_svg(const PlotPlan& plan, const Scenario& sc) {
  // Axes cover the state bounds, the start, the goal and every point.
  const StateBounds& sb = plan.state_bounds;
  double lo[3] = {sb.x.lo, sb.y.lo, sb.z.lo};
  double hi[3] = {sb.x.hi, sb.y.hi, sb.z.hi};
  for (const auto& v : plan.points) {
    for (int c = 0; c < 3; ++c)
      if (std::isfinite(v[c])) { lo[c] = std::min(lo[c], v[c]); hi[c] = std::max(hi[c], v[c]); }
  }
  const double plot_width = 760, left = 70, legend_width = 230;
  const double scale = plot_width / (hi[0] - lo[0]);
  Panel top{0, 1, lo[0], hi[0], lo[1], hi[1], left, 80, scale, "top", "Top view (x-y)", "x [m]", "y [m]"};
  Panel side{0, 2, lo[0], hi[0], lo[2], hi[2], left, top.top + top.height() + 90, scale, "side",
             "Side view (x-z); silhouettes are projections: overlap here is not contact", "x [m]", "z [m]"};
  const double width = left + plot_width + legend_width, height = side.top + side.height() + 60;

  std::string svg;
  svg += fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
                     "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\">\n", width, height);
  svg += "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
         "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 Z\" fill=\"#333\"/></marker></defs>\n";
  svg += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"#fff\"/>\n", width, height);
  int moving = 0;
  for (const auto& o : sc.obstacles) moving += o.moving ? 1 : 0;
  svg += fmt::format("<text x=\"{:.0f}\" y=\"28\" font-size=\"16\" font-weight=\"bold\">{}, {} stationary + "
                     "{} moving obstacles: {}</text>\n", left, plan.title,
                     static_cast<int>(sc.obstacles.size()) - moving, moving, plan.verdict);
  svg += fmt::format("<text x=\"{:.0f}\" y=\"50\" font-size=\"12\">{}</text>\n", left, plan.subline);
  panel(svg, top, sc, plan);
  panel(svg, side, sc, plan);

  // Legend.
  const double lx = left + plot_width + 20;
  double ly = top.top + 10;
  auto entry = [&](const std::string& mark, const std::string& text) {
    svg += fmt::format("<g transform=\"translate({:.0f},{:.0f})\">{}<text x=\"34\" y=\"4\" font-size=\"12\">"
                       "{}</text></g>\n", lx, ly, mark, text);
    ly += 24;
  };
  entry("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#1f3fbf\" stroke-width=\"2\"/>"
        "<circle cx=\"13\" cy=\"0\" r=\"2.5\" fill=\"#1f3fbf\"/>", plan.points_label);
  if (plan.flown->computed)
    entry("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#ff7f0e\" stroke-width=\"1.6\" "
          "stroke-dasharray=\"5 3\"/>", "flown path (Eq. 1)");
  if (plan.flown->enters)
    entry("<path d=\"M13,-7 L20,0 L13,7 L6,0 Z\" fill=\"#ff7f0e\" stroke=\"#000\"/>",
          "flown: deepest inside");
  entry("<circle cx=\"13\" cy=\"0\" r=\"5\" fill=\"#fff\" stroke=\"#1f3fbf\"/>", "start / goal");
  entry("<line x1=\"0\" y1=\"0\" x2=\"26\" y2=\"0\" stroke=\"#2ca02c\" stroke-dasharray=\"8 4\"/>",
        "reference line");
  entry("<rect x=\"3\" y=\"-7\" width=\"20\" height=\"14\" fill=\"#d62728\" fill-opacity=\"0.35\" "
        "stroke=\"#d62728\"/>", "obstacle silhouette");
  entry("<rect x=\"3\" y=\"-7\" width=\"20\" height=\"14\" fill=\"none\" stroke=\"#d62728\" "
        "stroke-dasharray=\"4 3\"/>", fmt::format("clearance (S = e^{})", plan.clearance));
  if (moving > 0) {
    entry("<rect x=\"3\" y=\"-7\" width=\"20\" height=\"14\" fill=\"#d62728\" fill-opacity=\"0.08\" "
          "stroke=\"#d62728\" stroke-opacity=\"0.3\"/>", "moving, at t = 0");
    entry("<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#333\" marker-end=\"url(#arrow)\"/>",
          "moving: track over flight");
    entry("<rect x=\"7.5\" y=\"-5.5\" width=\"11\" height=\"11\" fill=\"none\" stroke=\"#9467bd\" "
          "stroke-width=\"2\"/>", "vehicle at that encounter");
  }
  if (!plan.clearance_violations.empty())
    entry("<circle cx=\"13\" cy=\"0\" r=\"7\" fill=\"none\" stroke=\"#e00\" stroke-width=\"2.5\"/>",
          plan.clearance_violation_label);
  if (!plan.crossings.empty())
    entry("<path d=\"M8,-5 L18,5 M8,5 L18,-5\" stroke=\"#e00\" stroke-width=\"2.5\"/>",
          "segment below clearance");
  if (moving > 0) {
    ly += 6;
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\">moving obstacles drawn at</text>\n", lx, ly);
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\">the vehicle's closest approach</text>\n",
                       lx, ly + 14);
  }
  svg += "</svg>\n";
  return svg;
}

std::string render_svg_plot(const Spec& spec, const Scenario& sc, const Trajectory& tr) {
  const Kinematics k = recompute_kinematics(tr, sc);
  const VerifyReport report = verify_trajectory(spec, sc, tr);
  PlotPlan plan;
  for (const auto& pt : tr.points) plan.points.push_back({pt.x, pt.y, pt.z});
  plan.t_end = k.t.empty() ? 0.0 : k.t.back();
  plan.closest_approach_time = [&](const Obstacle& o) { return closest_approach_time(sc, tr, k, o); };
  plan.position_at = [&](double t) { return vehicle_at(tr, k, t); };
  plan.state_bounds = spec.state_bounds;
  plan.clearance = spec.clearance;
  plan.flown = &report.flown;
  for (const auto& viol : report.violations) {
    if (viol.check == "clearance") plan.clearance_violations.push_back(viol.point);
    if (viol.check == "segment_clearance" && viol.located) plan.crossings.push_back(viol.position);
  }
  plan.title = fmt::format("N = {}", report.points);
  plan.verdict = report.feasible ? std::string("verified feasible")
                                 : fmt::format("NOT feasible ({} violations)", report.violations.size());
  plan.subline = fmt::format("min h - eps_s at points = {:.3g}, along "
                     "segments {}{:.3g}; t_f = {:.2f} s; Ad = {:.3g} m (max {:.3g}); {}; status claimed \"{}\"",
                     report.min_clearance_margin, report.min_segment_exact ? "" : "&gt; ",
                     report.min_segment_margin, k.t.empty() ? 0.0 : k.t.back(), report.flyability.mean_deviation,
                     report.flyability.max_deviation, report.flown.computed ? (report.flown.enters ? "flown path enters an obstacle" : "flown path clear") : "flown path not computed",
                     tr.status);
  return render_plan_svg(plan, sc);
}

void write_svg_plot(const std::string& path, const Spec& spec, const Scenario& sc, const Trajectory& tr) {
  write_file_atomically(path, render_svg_plot(spec, sc, tr));
}

}  // namespace trajgen
