#include "verify/report_format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace trajgen {

namespace {
// JSON has no infinity: write null for a non-finite number.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
}  // namespace

std::string format_checks_text(const std::vector<CheckSummary>& summary, const std::vector<Violation>& violations,
                               double tolerance) {
  std::string out;
  out += fmt::format("{:<20} {:>9} {:>9} {:>14}\n", "check", "evaluated", "violated", "max violation");
  for (const auto& s : summary)
    out += fmt::format("{:<20} {:>9} {:>9} {:>14.3g}\n", s.check, s.evaluated, s.violated, s.max_violation);
  if (!violations.empty()) {
    out += fmt::format("violations ({}), tolerance {}:\n", violations.size(), tolerance);
    for (const auto& v : violations) out += fmt::format("  {}: {}\n", v.check, v.detail);
  }
  return out;
}

std::string format_flown_text(const Flyability& f, const FlownPath& flown, const char* point_prefix, int last_point) {
  std::string out;
  if (f.computed && f.integration_ok)
    out += fmt::format("flyability (Eq. 1, RK45 Dormand-Prince, rel tol 1e-10): Ad = {:.4g} m "
                       "(mean over {}1..{}{}), max {:.4g} m at {}{}\n",
                       f.mean_deviation, point_prefix, point_prefix, last_point, f.max_deviation, point_prefix,
                       f.max_deviation_point);
  else
    out += "flyability: not computed\n";
  out += flown.judgement() + "\n";
  return out;
}

nlohmann::json checks_to_json(const std::vector<CheckSummary>& summary) {
  nlohmann::json checks = nlohmann::json::object();
  for (const auto& s : summary)
    checks[s.check] = {{"evaluated", s.evaluated}, {"violated", s.violated}, {"max_violation", number(s.max_violation)}};
  return checks;
}

nlohmann::json violations_to_json(const std::vector<Violation>& violations) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : violations) {
    nlohmann::json e = {{"check", v.check}, {"amount", number(v.amount)}, {"detail", v.detail}};
    if (v.point >= 0) e["point"] = v.point;
    if (v.obstacle >= 0) e["obstacle"] = v.obstacle;
    list.push_back(e);
  }
  return list;
}

nlohmann::json flyability_to_json(const Flyability& f) {
  return {{"computed", f.computed && f.integration_ok},
          {"mean_deviation", number(f.mean_deviation)},
          {"max_deviation", number(f.max_deviation)},
          {"max_deviation_point", f.max_deviation_point}};
}

nlohmann::json flown_to_json(const Flyability& f, const FlownPath& fp) {
  nlohmann::json flown = {{"computed", fp.computed}, {"judgement", fp.judgement()}};
  if (fp.computed) {
    flown["clear"] = !fp.enters;
    flown["min_h"] = number(fp.min_h);
    flown["min_exact"] = fp.min_exact;
    if (fp.min_obstacle >= 0) {
      flown["min_segment"] = fp.min_segment;
      flown["min_obstacle"] = fp.min_obstacle;
      flown["min_time"] = number(fp.min_time);
      flown["min_position"] = {number(fp.min_position[0]), number(fp.min_position[1]), number(fp.min_position[2])};
    }
    if (fp.enters)
      flown["entry"] = {{"segment", fp.entry_segment}, {"obstacle", fp.entry_obstacle}, {"time", number(fp.entry_time)}};
    flown["ad_mean"] = number(f.mean_deviation);
    flown["ad_max"] = number(f.max_deviation);
    flown["pairs"] = fp.pairs;
    flown["screened"] = fp.pairs_screened;
  }
  if (!fp.computed && fp.breakdown_segment >= 0) {
    flown["breakdown"] = {{"segment", fp.breakdown_segment}, {"time", number(fp.breakdown_time)}};
    flown["clear_until_breakdown"] = !fp.enters;
    if (fp.enters)
      flown["entry"] = {{"segment", fp.entry_segment}, {"obstacle", fp.entry_obstacle}, {"time", number(fp.entry_time)}};
  }
  return flown;
}

std::string format_report_text(const VerifyReport& r) {
  std::string out;
  out += fmt::format("trajectory: N = {}, {} obstacle(s), status claimed \"{}\"\n", r.points, r.obstacles,
                     r.claimed_status);
  out += format_checks_text(r.summary, r.violations, r.tolerance);
  if (r.points > 0 && r.obstacles > 0 && r.min_clearance_point >= 0)
    out += fmt::format("closest approach at the points: h - eps_s = {:.6g} at P_{}, obstacle {}\n",
                       r.min_clearance_margin, r.min_clearance_point, r.min_clearance_obstacle);
  if (r.obstacles > 0 && r.segment_pairs > 0) {
    const std::string pairs = fmt::format("{} (segment, obstacle) pairs, {} screened as far (h - eps_s > {:g})",
                                          r.segment_pairs, r.segment_pairs_screened, kSegmentScreenMargin);
    if (r.min_segment_exact && r.min_segment_segment >= 0)
      out += fmt::format("closest approach along the segments: h - eps_s = {:.6g} on segment {} (P_{} to P_{}), "
                         "obstacle {}, t = {:.6g} s; {}\n",
                         r.min_segment_margin, r.min_segment_segment, r.min_segment_segment - 1,
                         r.min_segment_segment, r.min_segment_obstacle, r.min_segment_time, pairs);
    else if (r.min_segment_exact)
      out += fmt::format("closest approach along the segments: h - eps_s = {:.6g}; {}\n", r.min_segment_margin, pairs);
    else
      out += fmt::format("closest approach along the segments: h - eps_s > {:g} everywhere; {}\n",
                         r.min_segment_margin, pairs);
  }
  if (!r.t.empty()) out += fmt::format("recomputed: t_f = {:.6g} s, J_G = {:.10g}\n", r.t.back(), r.recomputed_cost);
  out += format_flown_text(r.flyability, r.flown, "P_", r.points + 1);
  for (const auto& n : r.notes) out += "note: " + n + "\n";
  size_t along = 0;
  for (const auto& v : r.violations) along += VerifyReport::is_segment_check(v.check) ? 1 : 0;
  if (r.feasible)
    out += "verdict: FEASIBLE (every constraint holds to 1e-6, at the points and along the segments)\n";
  else if (r.points_feasible)
    out += fmt::format("verdict: INFEASIBLE ({} violation(s), all along the segments; every check at the "
                       "points holds)\n", r.violations.size());
  else if (r.geometric_feasible)
    out += fmt::format("verdict: INFEASIBLE ({} violation(s): {} on the original controls, {} along the segments; "
                       "the geometric constraints of formats.md hold at the points)\n",
                       r.violations.size(), r.violations.size() - along, along);
  else
    out += fmt::format("verdict: INFEASIBLE ({} violation(s), {} of them along the segments)\n",
                       r.violations.size(), along);
  return out;
}

nlohmann::json report_to_json(const VerifyReport& r) {
  nlohmann::json j;
  j["verdict"] = r.verdict();
  j["feasible"] = r.feasible;
  j["points_feasible"] = r.points_feasible;
  j["geometric_feasible"] = r.geometric_feasible;
  j["claimed_status"] = r.claimed_status;
  j["points"] = r.points;
  j["obstacles"] = r.obstacles;
  j["tolerance"] = r.tolerance;
  j["checks"] = checks_to_json(r.summary);
  j["violations"] = violations_to_json(r.violations);
  j["min_clearance_margin"] = number(r.min_clearance_margin);
  nlohmann::json seg = {{"min_margin", number(r.min_segment_margin)},
                        {"exact", r.min_segment_exact},
                        {"pairs", r.segment_pairs},
                        {"screened", r.segment_pairs_screened},
                        {"screen_margin", kSegmentScreenMargin}};
  if (r.min_segment_segment >= 0) {
    seg["segment"] = r.min_segment_segment;
    seg["obstacle"] = r.min_segment_obstacle;
    seg["time"] = number(r.min_segment_time);
  }
  j["segment_clearance"] = seg;
  j["recomputed_cost"] = number(r.recomputed_cost);
  j["final_time"] = r.t.empty() ? nlohmann::json() : number(r.t.back());
  j["flyability"] = flyability_to_json(r.flyability);
  j["flown"] = flown_to_json(r.flyability, r.flown);
  j["notes"] = r.notes;
  return j;
}

}  // namespace trajgen
