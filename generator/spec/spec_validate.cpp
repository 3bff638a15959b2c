// Range checks of a spec (docs/spec.md, "Validation"). Order follows the
// JSON, so the first bad field in reading order is the one reported.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "spec/range_checks.hpp"
#include "spec/spec.hpp"
#include "spec/spec_parts.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

bool is_c_keyword(const std::string& name) {
  static const char* const keywords[] = {
      "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
      "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
      "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
      "volatile", "while", "_Bool", "_Complex", "_Imaginary"};
  return std::find(std::begin(keywords), std::end(keywords), name) != std::end(keywords);
}

}  // namespace

void validate_name(const std::string& name) {
  const auto is_start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  const auto is_rest = [&](char c) { return is_start(c) || (c >= '0' && c <= '9'); };
  // Names a folder and prefixes C symbols: a C identifier, short, not reserved.
  const bool ok = !name.empty() && name.size() <= 64 && is_start(name[0]) &&
                  std::all_of(name.begin(), name.end(), is_rest) && name[0] != '_' && !is_c_keyword(name);
  if (!ok)
    throw InputError(fmt::format(
        "name: must be a C identifier of 1 to 64 letters, digits and '_', starting with a letter, "
        "not a C keyword (got \"{}\")",
        name));
}

void validate_interval(const Interval& i, const std::string& path) {
  require_finite(i.lo, path + ".lo");
  require_finite(i.hi, path + ".hi");
  if (!(i.lo < i.hi)) throw InputError(fmt::format("{}: lo ({}) must be < hi ({})", path, i.lo, i.hi));
}

void validate_vehicle(const Vehicle& v) {
  require_positive(v.mass, "vehicle.mass");
  require_positive(v.air_density, "vehicle.air_density");
  require_positive(v.wing_area, "vehicle.wing_area");
  require_positive(v.gravity, "vehicle.gravity");
  require_at_least(v.cd0, 0.0, "vehicle.cd0");
  require_positive(v.wingspan, "vehicle.wingspan");
  require_positive(v.oswald_efficiency, "vehicle.oswald_efficiency");
  require_within(v.oswald_efficiency, 0.0, 1.0, "vehicle.oswald_efficiency");
  require_positive(v.cl_alpha, "vehicle.cl_alpha");
}

void validate_state_bounds(const StateBounds& b) {
  validate_interval(b.x, "state_bounds.x");
  validate_interval(b.y, "state_bounds.y");
  validate_interval(b.z, "state_bounds.z");
  validate_interval(b.v, "state_bounds.v");
  // Eq. 13 and Table 4 divide by v.
  require_positive(b.v.lo, "state_bounds.v.lo");
  validate_interval(b.gamma, "state_bounds.gamma");
  // Table 4 divides by cos(gamma); Eq. 15 gives angles in (-pi/2, pi/2).
  require_strictly_within(b.gamma.lo, -kHalfPi, kHalfPi, "state_bounds.gamma.lo");
  require_strictly_within(b.gamma.hi, -kHalfPi, kHalfPi, "state_bounds.gamma.hi");
  validate_interval(b.psi, "state_bounds.psi");
  // Headings are wrapped to (-pi, pi] (Eq. 14): bounds outside it mean nothing.
  require_within(b.psi.lo, -kPi, kPi, "state_bounds.psi.lo");
  require_within(b.psi.hi, -kPi, kPi, "state_bounds.psi.hi");
}

void validate_control_bounds(const ControlBounds& c) {
  // Table 4 is derived for alpha in [0, alpha_max], bank in [-phi_max,
  // phi_max] and thrust in [0, T_max]; other shapes would need other bounds.
  validate_interval(c.alpha, "control_bounds.alpha");
  if (c.alpha.lo != 0.0)
    throw InputError(fmt::format("control_bounds.alpha.lo: must be 0, as Table 4 assumes (got {})", c.alpha.lo));
  // Small-angle model (sin a ~ a) and cos(alpha) > 0.
  require_strictly_within(c.alpha.hi, 0.0, kHalfPi, "control_bounds.alpha.hi");
  validate_interval(c.bank, "control_bounds.bank");
  if (c.bank.lo != -c.bank.hi)
    throw InputError(fmt::format("control_bounds.bank: must be symmetric, lo = -hi, as Table 4 assumes (got [{}, {}])",
                                 c.bank.lo, c.bank.hi));
  require_strictly_within(c.bank.hi, 0.0, kHalfPi, "control_bounds.bank.hi");
  validate_interval(c.thrust, "control_bounds.thrust");
  if (c.thrust.lo != 0.0)
    throw InputError(fmt::format("control_bounds.thrust.lo: must be 0, as Table 4 assumes (got {})", c.thrust.lo));
}

double turn_margin_gravity_limit(const Vehicle& v, const StateBounds& b) {
  const double steepest = std::max(std::fabs(b.gamma.lo), std::fabs(b.gamma.hi));
  return v.gravity * std::cos(steepest) / b.v.hi;
}

double turn_margin_lift_limit(const Vehicle& v, const StateBounds& b, const ControlBounds& c) {
  return c.alpha.hi * std::cos(c.bank.hi) * v.air_density * b.v.lo * v.wing_area * v.cl_alpha / (2.0 * v.mass);
}

double turn_margin_gravity_limit(const Spec& s) { return turn_margin_gravity_limit(s.vehicle, s.state_bounds); }

double turn_margin_lift_limit(const Spec& s) {
  return turn_margin_lift_limit(s.vehicle, s.state_bounds, s.control_bounds);
}

void validate_turn_margin(double turn_margin, const Vehicle& v, const StateBounds& b, const ControlBounds& c) {
  require_positive(turn_margin, "turn_margin");
  require_below(turn_margin, turn_margin_gravity_limit(v, b), "turn_margin",
                "= min g cos(gamma) / v over the state bounds (Table 4)");
  require_below(turn_margin, turn_margin_lift_limit(v, b, c), "turn_margin",
                "= alpha_max cos(bank_max) rho v S C_La / (2M) at v = v.lo, else the omega_gamma bounds are empty");
}

void validate_obstacle_counts(int capacity, int slots) {
  require_integer_within(capacity, 0, kMaxObstacleCapacity, "obstacle_capacity");
  // A slot with nothing to hold is refused; no obstacles need no slot.
  require_integer_within(slots, capacity > 0 ? 1 : 0, std::min(capacity, kMaxObstacleSlots), "obstacle_slots");
}

void validate_scp_core(int max_iterations, double trust_radius, double penalty, double tolerance) {
  require_integer_within(max_iterations, 1, kMaxSolverIterations, "scp.max_iterations");
  // Upper limits as in the runtime's settings check (tg_scp.c, bad_settings).
  require_positive(trust_radius, "scp.trust_radius");
  require_within(trust_radius, 0.0, 1e6, "scp.trust_radius");
  require_positive(penalty, "scp.penalty");
  require_within(penalty, 0.0, 1e12, "scp.penalty");
  // A "feasible" trajectory claims every constraint to 1e-6 (formats.md).
  require_within(tolerance, 1e-14, 1e-6, "scp.tolerance");
}

void validate_qp_settings(const QpSettings& q) {
  require_integer_within(q.max_iterations, 1, kMaxSolverIterations, "qp.max_iterations");
  require_within(q.tolerance, 1e-14, 1e-3, "qp.tolerance");
}

void validate_spec(const Spec& s) {
  validate_name(s.name);
  require_integer_within(s.points, 1, kMaxPoints, "points");
  validate_obstacle_counts(s.obstacle_capacity, s.obstacle_slots);
  // 0 turns segment clearance off (the paper's problem: points only).
  require_integer_within(s.segment_slots, 0, std::min(s.obstacle_capacity, kMaxObstacleSlots),
                         "segment_slots");
  validate_vehicle(s.vehicle);
  validate_state_bounds(s.state_bounds);
  validate_control_bounds(s.control_bounds);
  require_at_least(s.weights.kappa, 0.0, "weights.kappa");
  require_at_least(s.weights.beta, 0.0, "weights.beta");
  require_at_least(s.weights.eta, 0.0, "weights.eta");
  require_at_least(s.weights.robustness, 0.0, "weights.robustness");
  require_positive(s.clearance, "clearance");
  require_within(s.standoff, 0.0, kMaxStandoff, "standoff");
  validate_turn_margin(s.turn_margin, s.vehicle, s.state_bounds, s.control_bounds);
  validate_qp_settings(s.qp);
  validate_scp_core(s.scp.max_iterations, s.scp.trust_radius, s.scp.penalty, s.scp.tolerance);
}

}  // namespace trajgen
