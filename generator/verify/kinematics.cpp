#include "verify/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajgen {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double wrap_to_pi(double d) { return d - 2.0 * kPi * std::ceil((d - kPi) / (2.0 * kPi)); }

Kinematics recompute_kinematics(const Trajectory& trajectory, const Scenario& scenario) {
  const auto& p = trajectory.points;
  const size_t n = p.size();
  Kinematics k;
  k.t.assign(n, 0.0);
  k.gamma.assign(n, 0.0);
  k.psi.assign(n, 0.0);
  k.v.resize(n);
  k.segment.assign(n, {});
  if (n == 0) return k;
  for (size_t i = 0; i < n; ++i) k.v[i] = p[i].v;
  if (n >= 2) k.v[n - 1] = k.v[n - 2];
  k.gamma[0] = scenario.gamma0;
  k.psi[0] = scenario.psi0;
  for (size_t i = 1; i < n; ++i) {
    SegmentKinematics& s = k.segment[i];
    const double dx = p[i].x - p[i - 1].x, dy = p[i].y - p[i - 1].y, dz = p[i].z - p[i - 1].z;
    const double horizontal = std::hypot(dx, dy);
    s.ds = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double speed_sum = k.v[i] + k.v[i - 1];
    s.defined = s.ds > 0.0 && speed_sum > 0.0;
    if (!s.defined) {
      k.t[i] = k.t[i - 1];
      k.gamma[i] = k.gamma[i - 1];
      k.psi[i] = k.psi[i - 1];
      continue;
    }
    s.dt = 2.0 * s.ds / speed_sum;
    s.gamma = std::atan(dz / horizontal);  // +-pi/2 when vertical
    s.psi = horizontal > 0.0 ? std::atan2(dy, dx) : k.psi[i - 1];
    s.a = (k.v[i] * k.v[i] - k.v[i - 1] * k.v[i - 1]) / (2.0 * s.ds);
    s.omega_gamma = (s.gamma - k.gamma[i - 1]) * speed_sum / (2.0 * s.ds);
    s.omega_psi = wrap_to_pi(s.psi - k.psi[i - 1]) * speed_sum / (2.0 * s.ds);
    s.v_mid = 0.5 * speed_sum;
    s.gamma_mid = 0.5 * (k.gamma[i - 1] + s.gamma);
    k.t[i] = k.t[i - 1] + s.dt;
    k.gamma[i] = s.gamma;
    k.psi[i] = s.psi;
  }
  return k;
}

std::array<double, 3> obstacle_center(const Obstacle& o, double t) {
  if (!o.moving) return o.center;
  const double cg = std::cos(o.path_angle);
  return {o.center[0] + o.speed * std::cos(o.heading) * cg * t,
          o.center[1] + o.speed * std::sin(o.heading) * cg * t,
          o.center[2] + o.speed * std::sin(o.path_angle) * t};
}

double obstacle_log_distance(const Obstacle& o, const std::array<double, 3>& center,
                             const std::array<double, 3>& p) {
  // ln S = ln sum_k exp(e_k ln|d_k / a_k|), by log-sum-exp.
  std::array<double, 3> term;
  double largest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double d = std::fabs((p[k] - center[k]) / o.semi_axes[k]);
    term[k] = d > 0.0 ? o.exponents[k] * std::log(d) : -std::numeric_limits<double>::infinity();
    largest = std::max(largest, term[k]);
  }
  if (!(largest > -std::numeric_limits<double>::infinity())) return largest;
  // |d/a| overflowed (a denormal semi-axis, say): S is +inf there, the point
  // is outside by any measure; exp(inf - inf) below would make it NaN.
  if (largest == std::numeric_limits<double>::infinity()) return largest;
  double sum = 0.0;
  for (double e : term) sum += std::exp(e - largest);
  return largest + std::log(sum);
}

std::array<double, 3> position_on_segment(const Trajectory& trajectory, const Kinematics& k,
                                          int i, double tau) {
  const auto& from = trajectory.points[i - 1];
  const auto& to = trajectory.points[i];
  const SegmentKinematics& s = k.segment[i];
  if (!s.defined) return {from.x, from.y, from.z};
  const double tau_c = std::clamp(tau, 0.0, s.dt);
  const double accel = (k.v[i] - k.v[i - 1]) / s.dt;
  const double travelled = k.v[i - 1] * tau_c + 0.5 * accel * tau_c * tau_c;
  const double f = std::clamp(travelled / s.ds, 0.0, 1.0);
  return {from.x + f * (to.x - from.x), from.y + f * (to.y - from.y), from.z + f * (to.z - from.z)};
}

}  // namespace trajgen
