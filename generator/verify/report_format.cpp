#include "verify/report_format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace trajgen {

namespace {
// JSON has no infinity: write null for a non-finite number.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
}  // namespace

std::string format_report_text(const VerifyReport& r) {
  std::string out;
  out += fmt::format("trajectory: N = {}, {} obstacle(s), status claimed \"{}\"\n", r.points, r.obstacles,
                     r.claimed_status);
  out += fmt::format("{:<20} {:>9} {:>9} {:>14}\n", "check", "evaluated", "violated", "max violation");
  for (const auto& s : r.summary)
    out += fmt::format("{:<20} {:>9} {:>9} {:>14.3g}\n", s.check, s.evaluated, s.violated, s.max_violation);
  if (!r.violations.empty()) {
    out += fmt::format("violations ({}), tolerance {}:\n", r.violations.size(), r.tolerance);
    for (const auto& v : r.violations) out += fmt::format("  {}: {}\n", v.check, v.detail);
  }
  if (r.points > 0 && r.obstacles > 0 && r.min_clearance_point >= 0)
    out += fmt::format("closest approach: h - eps_s = {:.6g} at P_{}, obstacle {} "
                       "(sampled between points: {:.6g})\n",
                       r.min_clearance_margin, r.min_clearance_point, r.min_clearance_obstacle,
                       r.min_margin_between_points);
  if (!r.t.empty()) out += fmt::format("recomputed: t_f = {:.6g} s, J_G = {:.10g}\n", r.t.back(), r.recomputed_cost);
  const Flyability& f = r.flyability;
  if (f.computed && f.integration_ok)
    out += fmt::format("flyability (Eq. 1, RK45 Dormand-Prince, rel tol 1e-10): Ad = {:.4g} m "
                       "(mean over P_1..P_{}), max {:.4g} m at P_{}\n",
                       f.mean_deviation, r.points + 1, f.max_deviation, f.max_deviation_point);
  else
    out += "flyability: not computed\n";
  for (const auto& n : r.notes) out += "note: " + n + "\n";
  if (r.feasible)
    out += "verdict: FEASIBLE (every constraint holds to 1e-6)\n";
  else if (r.geometric_feasible)
    out += fmt::format("verdict: INFEASIBLE ({} violation(s), all on the original controls; the geometric "
                       "constraints of formats.md hold)\n", r.violations.size());
  else
    out += fmt::format("verdict: INFEASIBLE ({} violation(s))\n", r.violations.size());
  return out;
}

nlohmann::json report_to_json(const VerifyReport& r) {
  nlohmann::json j;
  j["verdict"] = r.verdict();
  j["feasible"] = r.feasible;
  j["geometric_feasible"] = r.geometric_feasible;
  j["claimed_status"] = r.claimed_status;
  j["points"] = r.points;
  j["obstacles"] = r.obstacles;
  j["tolerance"] = r.tolerance;
  nlohmann::json checks = nlohmann::json::object();
  for (const auto& s : r.summary)
    checks[s.check] = {{"evaluated", s.evaluated}, {"violated", s.violated}, {"max_violation", number(s.max_violation)}};
  j["checks"] = checks;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : r.violations) {
    nlohmann::json e = {{"check", v.check}, {"amount", number(v.amount)}, {"detail", v.detail}};
    if (v.point >= 0) e["point"] = v.point;
    if (v.obstacle >= 0) e["obstacle"] = v.obstacle;
    list.push_back(e);
  }
  j["violations"] = list;
  j["min_clearance_margin"] = number(r.min_clearance_margin);
  j["min_margin_between_points"] = number(r.min_margin_between_points);
  j["recomputed_cost"] = number(r.recomputed_cost);
  j["final_time"] = r.t.empty() ? nlohmann::json() : number(r.t.back());
  const Flyability& f = r.flyability;
  j["flyability"] = {{"computed", f.computed && f.integration_ok},
                     {"mean_deviation", number(f.mean_deviation)},
                     {"max_deviation", number(f.max_deviation)},
                     {"max_deviation_point", f.max_deviation_point}};
  j["notes"] = r.notes;
  return j;
}

}  // namespace trajgen
