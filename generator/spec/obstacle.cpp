// Geometry of one superellipsoid obstacle (problem.md Eq. 2).
#include <algorithm>
#include <cmath>
#include "spec/scenario.hpp"
extern "C" {
#include "tg_math.h"
}

namespace trajgen {

// With the runtime's sin and cos: the same bits as tg_obstacle_velocity.
std::array<double, 3> Obstacle::velocity() const {
  if (!moving) return {0.0, 0.0, 0.0};
  const double horizontal = speed * tg_cos(path_angle);
  return {horizontal * tg_cos(heading), horizontal * tg_sin(heading), speed * tg_sin(path_angle)};
}

std::array<double, 3> Obstacle::center_at(double t) const {
  const std::array<double, 3> v = velocity();
  return {center[0] + v[0] * t, center[1] + v[1] * t, center[2] + v[2] * t};
}

double superellipsoid_level(const Obstacle& o, const std::array<double, 3>& point, double t) {
  const std::array<double, 3> c = o.center_at(t);
  double level = 0.0;
  for (std::size_t k = 0; k < 3; ++k) level += std::pow(std::fabs((point[k] - c[k]) / o.semi_axes[k]), o.exponents[k]);
  return level;
}

double obstacle_clearance(const Obstacle& o, const std::array<double, 3>& point, double t) {
  return std::log(superellipsoid_level(o, point, t));  // -inf at the centre: inside
}

// With the runtime's log: the same level as tg_clearance_level.
double clearance_level(const Obstacle& o, double clearance, double standoff) {
  if (!(standoff > 0.0)) return clearance;
  double a_min = o.semi_axes[0], p_max = o.exponents[0];
  for (std::size_t k = 1; k < 3; ++k) {
    a_min = std::min(a_min, o.semi_axes[k]);
    p_max = std::max(p_max, o.exponents[k]);
  }
  double m = p_max * tg_log(1.0 + standoff / a_min);
  // unequal exponents: S <= 2 (1 + d/a_min)^p_max within d of the body
  if (!(o.exponents[0] == o.exponents[1] && o.exponents[1] == o.exponents[2])) m += tg_log(2.0);
  return m > clearance ? m : clearance;
}

int first_obstacle_blocking_endpoints(const Scenario& s, double clearance_eps, double standoff) {
  const std::array<double, 3> start{s.x0, s.y0, s.z0}, goal{s.xg, s.yg, s.zg};
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
    const Obstacle& o = s.obstacles[k];
    const double clearance = clearance_level(o, clearance_eps, standoff);
    // "not >=" so that a NaN level counts as blocked.
    if (!(obstacle_clearance(o, start, 0.0) >= clearance)) return static_cast<int>(k);
    if (!o.moving && !(obstacle_clearance(o, goal, 0.0) >= clearance)) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace trajgen
