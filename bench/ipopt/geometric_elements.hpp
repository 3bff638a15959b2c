// The local elements of the geometric NLP (problem.md Sec. 3), written once
// over the scalar type T (double, or Jet<K> for exact derivatives).
//
//  - a segment element: segment i from P_{i-1} to P_i, with P_{i-2} for the
//    previous angles; gives delta s_i^2, delta t_i, gamma_i, the Table-4
//    control bounds of segment i at (v_i, gamma_i) with the bound functions
//    moved to one side, and the spacing equality delta s_i^2 - delta s_{i-1}^2;
//  - an obstacle element: one point and its time t against one obstacle;
//    gives h = ln S and the robustness term exp(1/S) - 1 (no overflow guard:
//    the honest function).
#pragma once
#include <cmath>
#include <type_traits>

#include "ipopt/jet.hpp"

namespace trajgen::ipopt {

// Vehicle and bound constants the segment element needs (from the Spec).
struct SegmentConstants {
  double mass, air_density, wing_area, gravity, cd0, cl_alpha;
  double alpha_max, bank_max, thrust_max, turn_margin;
};

template <class T>
struct SegmentInput {
  bool has_before = false;  // P_{i-2} exists (i >= 2); else gamma0, psi0 are used
  T before[3];              // P_{i-2}
  T from[3];                // P_{i-1}
  T to[3];                  // P_i
  T v_from, v_to;           // v_{i-1}, v_i
  double gamma0 = 0, psi0 = 0;
};

template <class T>
struct SegmentOutput {
  T length_squared;   // delta s_i^2
  T duration;         // delta t_i (Eq. 13)
  T gamma;            // gamma_i (Eq. 15), bounded for i = 1..N+1
  T accel_shifted;    // a_i - a_lo(v_i, gamma_i)             in [0, T_max / M]
  T pitch_low;        // omega_gamma_i + g cos(gamma_i) / v_i  in [eps_c, inf)
  T pitch_high;       // omega_gamma_i - omega_gamma_hi(v_i, gamma_i) in (-inf, 0]
  T yaw_scaled;       // omega_psi_i cos(gamma_i)              in [-eps_c, eps_c]
  T spacing;          // delta s_i^2 - delta s_{i-1}^2 (only when has_before)
};

// psi_i - psi_{i-1} wrapped to (-pi, pi]: a shift by 2 pi changes the value only.
template <class T>
T wrapped_difference(const T& a, const T& b) {
  T d = a - b;
  const double pi = 3.14159265358979323846;
  double value;
  if constexpr (std::is_same_v<T, double>) value = d; else value = d.v;
  double shift = 0;
  while (value + shift > pi) shift -= 2 * pi;
  while (value + shift <= -pi) shift += 2 * pi;
  return d + shift;
}

template <class T>
SegmentOutput<T> evaluate_segment(const SegmentInput<T>& in, const SegmentConstants& c) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  SegmentOutput<T> out;
  const T dx = in.to[0] - in.from[0], dy = in.to[1] - in.from[1], dz = in.to[2] - in.from[2];
  const T horizontal_sq = dx * dx + dy * dy;
  out.length_squared = horizontal_sq + dz * dz;
  const T length = sqrt(out.length_squared);
  out.gamma = atan2(dz, sqrt(horizontal_sq));
  const T psi = atan2(dy, dx);
  T gamma_before = T(), psi_before = T();
  if (in.has_before) {
    const T bx = in.from[0] - in.before[0], by = in.from[1] - in.before[1],
            bz = in.from[2] - in.before[2];
    const T before_horizontal_sq = bx * bx + by * by;
    gamma_before = atan2(bz, sqrt(before_horizontal_sq));
    psi_before = atan2(by, bx);
    out.spacing = out.length_squared - (before_horizontal_sq + bz * bz);
  } else {
    gamma_before = gamma_before + in.gamma0;
    psi_before = psi_before + in.psi0;
    out.spacing = T();
  }
  const T speed_sum = in.v_from + in.v_to;
  out.duration = 2.0 * length / speed_sum;
  const T rate_factor = speed_sum / (2.0 * length);  // 1 / delta t_i
  const T accel = (in.v_to * in.v_to - in.v_from * in.v_from) / (2.0 * length);
  const T omega_gamma = (out.gamma - gamma_before) * rate_factor;
  const T omega_psi = wrapped_difference(psi, psi_before) * rate_factor;

  const T cos_gamma = cos(out.gamma);
  const double half_rho_s = 0.5 * c.air_density * c.wing_area;
  // Table 4 (problem.md Sec. 2) at (v_i, gamma_i).
  out.accel_shifted =
      accel + (half_rho_s * c.cd0 * in.v_to * in.v_to + c.mass * c.gravity * sin(out.gamma)) / c.mass;
  const T gravity_turn = c.gravity * cos_gamma / in.v_to;
  out.pitch_low = omega_gamma + gravity_turn;
  const double lift_rate = c.alpha_max * std::cos(c.bank_max) * c.air_density * c.wing_area *
                           c.cl_alpha / (2.0 * c.mass);
  out.pitch_high = omega_gamma + gravity_turn - lift_rate * in.v_to;
  out.yaw_scaled = omega_psi * cos_gamma;
  return out;
}

struct ObstacleConstants {
  double center[3], velocity[3], semi_axes[3], exponents[3];
};

template <class T>
struct ObstacleOutput {
  T clearance;   // h = ln S (Eq. 2)
  T robustness;  // exp(1/S) - 1 (Eq. 7 without the weight)
};

template <class T>
ObstacleOutput<T> evaluate_obstacle(const T& x, const T& y, const T& z, const T& t,
                                    const ObstacleConstants& o) {
  using std::exp;
  using std::log;
  const T p[3] = {x, y, z};
  T level = T();
  for (int k = 0; k < 3; ++k) {
    const T offset = (p[k] - o.center[k] - o.velocity[k] * t) / o.semi_axes[k];
    level = level + pow_abs(offset, o.exponents[k]);
  }
  return {log(level), exp(1.0 / level) - 1.0};
}

}  // namespace trajgen::ipopt
