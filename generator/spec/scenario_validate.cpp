// Range checks of a scenario, alone and against a spec (docs/spec.md,
// "Scenario rules").
#include <cmath>
#include <fmt/format.h>

#include "spec/json_reader.hpp"
#include "spec/range_checks.hpp"
#include "spec/scenario.hpp"

namespace trajgen {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

void validate_obstacle(const Obstacle& o, const std::string& path) {
  // Physical ranges (docs/spec.md), the same as the C runtime's: inside
  // them no clearance of a point within the state bounds can overflow.
  for (std::size_t k = 0; k < 3; ++k)
    require_within(o.center[k], -kMaxObstacleCenter, kMaxObstacleCenter, element_path(path + ".center", k));
  for (std::size_t k = 0; k < 3; ++k)
    require_within(o.semi_axes[k], kMinSemiAxis, kMaxSemiAxis, element_path(path + ".semi_axes", k));
  // p >= 2 keeps S_j smooth (Eq. 2); the cap keeps |d/a|^p representable.
  for (std::size_t k = 0; k < 3; ++k)
    require_within(o.exponents[k], 2.0, kMaxObstacleExponent, element_path(path + ".exponents", k));
  if (!o.moving) return;
  require_within(o.speed, 0.0, kMaxObstacleSpeed, path + ".velocity.speed");
  require_within(o.heading, -kPi, kPi, path + ".velocity.heading");
  require_within(o.path_angle, -kHalfPi, kHalfPi, path + ".velocity.path_angle");
}

void require_in_bounds(double value, const Interval& bounds, const std::string& path, const char* bound_name) {
  if (!(value >= bounds.lo && value <= bounds.hi))
    throw InputError(fmt::format("{}: {} is outside the spec's state_bounds.{} [{}, {}]", path, value, bound_name,
                                 bounds.lo, bounds.hi));
}

void validate_against_spec(const Scenario& s, const Spec& spec) {
  if (s.obstacles.size() > static_cast<std::size_t>(spec.obstacle_capacity))
    throw InputError(fmt::format("obstacles: {} obstacles, more than the obstacle_capacity {} of spec \"{}\"",
                                 s.obstacles.size(), spec.obstacle_capacity, spec.name));
  const StateBounds& b = spec.state_bounds;
  require_in_bounds(s.x0, b.x, "start.x", "x");
  require_in_bounds(s.y0, b.y, "start.y", "y");
  require_in_bounds(s.z0, b.z, "start.z", "z");
  require_in_bounds(s.v0, b.v, "start.v", "v");
  require_in_bounds(s.gamma0, b.gamma, "start.gamma", "gamma");
  require_in_bounds(s.psi0, b.psi, "start.psi", "psi");
  require_in_bounds(s.xg, b.x, "goal.x", "x");
  require_in_bounds(s.yg, b.y, "goal.y", "y");
  require_in_bounds(s.zg, b.z, "goal.z", "z");
  const int k = first_obstacle_blocking_endpoints(s, spec.clearance, spec.standoff);
  if (k < 0) return;
  const Obstacle& o = s.obstacles[static_cast<std::size_t>(k)];
  const double level = clearance_level(o, spec.clearance, spec.standoff);
  const double h_start = obstacle_clearance(o, {s.x0, s.y0, s.z0}, 0.0);
  const bool start_blocked = !(h_start >= level);
  const double h = start_blocked ? h_start : obstacle_clearance(o, {s.xg, s.yg, s.zg}, 0.0);
  throw InputError(fmt::format("obstacles[{}]: the {} ({}, {}, {}) lies within this obstacle's clearance "
                               "(h = {:.6g} < clearance {}{})",
                               k, start_blocked ? "start" : "goal", start_blocked ? s.x0 : s.xg,
                               start_blocked ? s.y0 : s.yg, start_blocked ? s.z0 : s.zg, h, level,
                               start_blocked ? " at t = 0" : ""));
}

}  // namespace

void validate_scenario(const Scenario& s, const Spec* spec) {
  require_finite(s.x0, "start.x");
  require_finite(s.y0, "start.y");
  require_finite(s.z0, "start.z");
  require_positive(s.v0, "start.v");  // Eq. 13 divides by v
  require_strictly_within(s.gamma0, -kHalfPi, kHalfPi, "start.gamma");
  require_within(s.psi0, -kPi, kPi, "start.psi");
  require_finite(s.xg, "goal.x");
  require_finite(s.yg, "goal.y");
  require_finite(s.zg, "goal.z");
  if (s.xg == s.x0 && s.yg == s.y0 && s.zg == s.z0)
    throw InputError("goal: must differ from the start (segments of zero length)");
  require_within(s.y_ref, -kMaxReference, kMaxReference, "reference.y");
  require_within(s.z_ref, -kMaxReference, kMaxReference, "reference.z");
  if (s.obstacles.size() > kMaxScenarioObstacles)
    throw InputError(fmt::format("obstacles: {} obstacles, more than the limit of {}", s.obstacles.size(),
                                 kMaxScenarioObstacles));
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) validate_obstacle(s.obstacles[k], element_path("obstacles", k));
  if (spec) validate_against_spec(s, *spec);
}

}  // namespace trajgen
