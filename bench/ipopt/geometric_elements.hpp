// The local elements of the geometric NLP (problem.md Sec. 3), written once
// over the scalar type T (double, or Jet<K> for exact derivatives).
//
//  - a segment element: segment i from P_{i-1} to P_i, with P_{i-2} for the
//    previous angles; gives delta s_i^2, delta t_i, gamma_i, the Table-4
//    control bounds of segment i at (v_i, gamma_i) with the bound functions
//    moved to one side, and the spacing equality delta s_i^2 - delta s_{i-1}^2;
//    and the same rows at the segment's midpoint state with the thrust
//    bounds a_lo*, a_hi* (docs/control_bounds.md), as the runtime has them;
//  - an obstacle element: one point and its time t against one obstacle;
//    gives h = ln S and the robustness term exp(1/S) - 1 outside the body
//    (inside, the runtime's quadratic continuation, so nothing overflows);
//  - a segment sample: the point at arc fraction tau of segment i and its
//    time under the constant-acceleration law the verifier uses.
#pragma once
#include <cmath>
#include <type_traits>

#include "ipopt/jet.hpp"

namespace trajgen::ipopt {

// Vehicle and bound constants the segment element needs (from the Spec).
struct SegmentConstants {
  double mass, air_density, wing_area, gravity, cd0, cl_alpha;
  double alpha_max, bank_max, thrust_max, turn_margin;
  double k_induced;  // K = 1/(pi A e) from the spec (never the paper's rounded 0.045)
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
  // The same rows at the midpoint state (vbar, gbar) = ((v_{i-1} + v_i)/2,
  // (gamma_{i-1} + gamma_i)/2), where the controls are recovered; the
  // acceleration rows use the thrust bounds instead of Table 4's:
  T mid_accel_low;    // a_i - a_lo*(vbar, gbar, F)            in [0, inf)   (exactly T >= 0)
  T mid_accel_high;   // a_i - a_hi*(vbar, gbar, F)            in (-inf, 0]  (sufficient for T <= T_max)
  T mid_pitch_low;    // omega_gamma_i + g cos(gbar) / vbar     in [eps_c, inf)
  T mid_pitch_high;   // omega_gamma_i - omega_gamma_hi(vbar, gbar) in (-inf, 0]
  T mid_yaw_scaled;   // omega_psi_i cos(gbar)                  in [-eps_c, eps_c]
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

  // Midpoint state: the runtime's tg_control_rows with exact_thrust.
  const T v_mid = 0.5 * speed_sum;
  const T gamma_mid = 0.5 * (out.gamma + gamma_before);
  const T cos_mid = cos(gamma_mid), sin_mid = sin(gamma_mid);
  const T q_mid = half_rho_s * v_mid * v_mid;  // Q = rho S v^2 / 2
  const T f_vertical = v_mid * omega_gamma + c.gravity * cos_mid;
  const T f_horizontal = v_mid * cos_mid * omega_psi;
  const T f_squared = f_vertical * f_vertical + f_horizontal * f_horizontal;
  // abar = M F / (Q CLa) > 0: F >= vbar eps_c > 0 wherever mid_pitch_low holds.
  const T alpha_bar = c.mass * sqrt(f_squared) / (q_mid * c.cl_alpha);
  const T drag_and_weight = (q_mid * c.cd0 + c.k_induced * c.mass * c.mass * f_squared / q_mid +
                             c.mass * c.gravity * sin_mid) / c.mass;
  out.mid_accel_low = accel + drag_and_weight;
  out.mid_accel_high = accel + drag_and_weight - c.thrust_max / c.mass * cos(alpha_bar);
  const T gravity_turn_mid = c.gravity * cos_mid / v_mid;
  out.mid_pitch_low = omega_gamma + gravity_turn_mid;
  out.mid_pitch_high = omega_gamma + gravity_turn_mid - lift_rate * v_mid;
  out.mid_yaw_scaled = omega_psi * cos_mid;
  return out;
}

// The point of segment i at arc fraction tau and its time: from + tau (to -
// from), t_{i-1} + 2 tau ds / (v_{i-1} + sqrt(v_{i-1}^2 + tau (v_i^2 -
// v_{i-1}^2))) (StraightSegment::time_at of the verifier, written out).
template <class T>
struct SampleOutput {
  T position[3];
  T time;
};

template <class T>
SampleOutput<T> evaluate_sample(const T (&from)[3], const T (&to)[3], const T& v_from, const T& v_to,
                                const T& t_from, double tau) {
  using std::sqrt;
  SampleOutput<T> out;
  const T d[3] = {to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  for (int k = 0; k < 3; ++k) out.position[k] = from[k] + tau * d[k];
  const T length = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const T speed_there = sqrt(v_from * v_from + tau * (v_to * v_to - v_from * v_from));
  out.time = t_from + 2.0 * tau * length / (v_from + speed_there);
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
  // The robustness term as the runtime has it (tg_robustness): exp(1/S) - 1
  // for S >= 1 (outside the body: every feasible point, so J_G is the
  // paper's there), and inside the body its second-order expansion at S = 1,
  // (e - 1) - e (S - 1) + 1.5 e (S - 1)^2 (value, slope and curvature match
  // at S = 1). Without it a start deep in an obstacle overflows exp(1/S):
  // Ipopt stopped at the start with Invalid_Number_Detected on 10 of 10 hard
  // scenarios from the straight line.
  double s_value;
  if constexpr (std::is_same_v<T, double>) s_value = level; else s_value = level.v;
  const double e = 2.71828182845904523536;
  if (s_value >= 1.0) return {log(level), exp(1.0 / level) - 1.0};
  const T d = level - 1.0;
  return {log(level), (e - 1.0) - e * d + 1.5 * e * d * d};
}

}  // namespace trajgen::ipopt
