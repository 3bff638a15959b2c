// The vehicle as the verifier sees it: full dynamics (Eq. 1), the exact map
// from original to simplified controls (Eq. 9), the Table 4 bounds and an
// inversion of Eq. 9. Written from problem.md alone, independently of the
// runtime's C code, so the two can check each other.
#pragma once
#include <array>
#include "spec/spec.hpp"

namespace trajgen {

using FlightState = std::array<double, 6>;  // x y z v gamma psi

struct OriginalControls {
  double thrust = 0, bank = 0, alpha = 0;
};

struct SimplifiedControls {
  double a = 0, omega_gamma = 0, omega_psi = 0;
};

struct Table4Bounds {
  Interval a, omega_gamma, omega_psi;
};

class FlightModel {
 public:
  explicit FlightModel(const Spec& spec);

  // Eq. 1: time derivative of the state under constant original controls.
  FlightState derivative(const FlightState& s, const OriginalControls& u) const;
  // Eq. 9 at speed v and path angle gamma.
  SimplifiedControls simplified(double v, double gamma, const OriginalControls& u) const;
  // Table 4 at (v, gamma).
  Table4Bounds table4(double v, double gamma) const;
  // The acceleration interval within which Eq. 9 solved at (v, gamma) needs
  // 0 <= thrust <= T_max, given the turn rates (docs/control_bounds.md):
  // lo = -(q S CD0 + K (M F)^2 / (q S) + M g sin(gamma)) / M (exact for T >= 0),
  // hi = (T_max cos(abar) - q S CD0 - K (M F)^2 / (q S) - M g sin(gamma)) / M
  // (sufficient for T <= T_max), F = |(v wg + g cos(gamma), v cos(gamma) wp)|,
  // abar = M F / (q S CLa).
  Interval thrust_limited_a(double v, double gamma, double omega_gamma, double omega_psi) const;
  // Solves Eq. 9 for u given the simplified controls at (v, gamma). The bank
  // angle and the total normal force follow in closed form; alpha then solves
  // one scalar equation (safeguarded Newton). Returns false when no solution
  // was found to 1e-12; u then holds the last iterate.
  bool invert(double v, double gamma, const SimplifiedControls& target,
              OriginalControls& u) const;

 private:
  double half_rho_s(double v) const;  // 1/2 rho v^2 S
  double mass_, rho_, wing_area_, g_, cd0_, k_, cl_alpha_;
  double alpha_max_, bank_max_, thrust_max_, turn_margin_;
};

}  // namespace trajgen
