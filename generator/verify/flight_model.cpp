#include "verify/flight_model.hpp"

#include <cmath>

namespace trajgen {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

FlightModel::FlightModel(const Spec& spec)
    : mass_(spec.vehicle.mass),
      rho_(spec.vehicle.air_density),
      wing_area_(spec.vehicle.wing_area),
      g_(spec.vehicle.gravity),
      cd0_(spec.vehicle.cd0),
      // K = 1/(pi A e), A = b^2/S (problem.md Sec. 1), computed here so the
      // verifier depends on the spec's data only.
      k_(1.0 / (kPi * spec.vehicle.wingspan * spec.vehicle.wingspan /
                spec.vehicle.wing_area * spec.vehicle.oswald_efficiency)),
      cl_alpha_(spec.vehicle.cl_alpha),
      alpha_max_(spec.control_bounds.alpha.hi),
      bank_max_(spec.control_bounds.bank.hi),
      thrust_max_(spec.control_bounds.thrust.hi),
      turn_margin_(spec.turn_margin) {}

double FlightModel::half_rho_s(double v) const { return 0.5 * rho_ * v * v * wing_area_; }

FlightState FlightModel::derivative(const FlightState& s, const OriginalControls& u) const {
  const double v = s[3], gamma = s[4], psi = s[5];
  const double q = half_rho_s(v);
  const double cl = cl_alpha_ * u.alpha;
  const double lift = q * cl;
  const double drag = q * (cd0_ + k_ * cl * cl);
  const double normal = lift + u.thrust * std::sin(u.alpha);
  FlightState d;
  d[0] = v * std::cos(psi) * std::cos(gamma);
  d[1] = v * std::sin(psi) * std::cos(gamma);
  d[2] = v * std::sin(gamma);
  d[3] = (-drag + u.thrust * std::cos(u.alpha) - mass_ * g_ * std::sin(gamma)) / mass_;
  d[4] = (normal * std::cos(u.bank) - mass_ * g_ * std::cos(gamma)) / (mass_ * v);
  d[5] = normal * std::sin(u.bank) / (mass_ * v * std::cos(gamma));
  return d;
}

SimplifiedControls FlightModel::simplified(double v, double gamma,
                                           const OriginalControls& u) const {
  FlightState s{0, 0, 0, v, gamma, 0};
  const FlightState d = derivative(s, u);
  return {d[3], d[4], d[5]};
}

Table4Bounds FlightModel::table4(double v, double gamma) const {
  const double q = half_rho_s(v);
  const double weight_along = mass_ * g_ * std::sin(gamma);
  const double gravity_turn = g_ * std::cos(gamma) / v;
  Table4Bounds b;
  b.a = {-(q * cd0_ + weight_along) / mass_, (thrust_max_ - q * cd0_ - weight_along) / mass_};
  b.omega_gamma = {-gravity_turn + turn_margin_,
                   alpha_max_ * std::cos(bank_max_) * rho_ * v * wing_area_ * cl_alpha_ /
                           (2.0 * mass_) - gravity_turn};
  b.omega_psi = {-turn_margin_ / std::cos(gamma), turn_margin_ / std::cos(gamma)};
  return b;
}

Interval FlightModel::thrust_limited_a(double v, double gamma, double omega_gamma,
                                       double omega_psi) const {
  const double q = half_rho_s(v);  // the force 1/2 rho v^2 S
  const double force = mass_ * std::hypot(v * omega_gamma + g_ * std::cos(gamma),
                                          v * std::cos(gamma) * omega_psi);
  const double alpha_bound = force / (q * cl_alpha_);  // lift alone carries the normal force
  const double drag = q * cd0_ + k_ * force * force / q;  // induced drag at alpha_bound
  const double weight_along = mass_ * g_ * std::sin(gamma);
  return {-(drag + weight_along) / mass_,
          (thrust_max_ * std::cos(alpha_bound) - drag - weight_along) / mass_};
}

bool FlightModel::invert(double v, double gamma, const SimplifiedControls& target,
                         OriginalControls& u) const {
  const double q = half_rho_s(v);
  const double cg = std::cos(gamma);
  // Normal force N (lift + thrust sin alpha) and bank from the two turn rates:
  // N cos(bank) = M v wg + M g cos(gamma), N sin(bank) = M v cos(gamma) wp.
  const double n_vertical = mass_ * v * target.omega_gamma + mass_ * g_ * cg;
  const double n_lateral = mass_ * v * cg * target.omega_psi;
  const double normal = std::hypot(n_vertical, n_lateral);
  u.bank = std::atan2(n_lateral, n_vertical);
  // Along the velocity: T cos(alpha) - q K CLa^2 alpha^2 = M a + q CD0 + M g sin(gamma).
  const double along = mass_ * target.a + q * cd0_ + mass_ * g_ * std::sin(gamma);
  const double kk = q * k_ * cl_alpha_ * cl_alpha_;
  auto thrust_of = [&](double alpha) { return (along + kk * alpha * alpha) / std::cos(alpha); };
  // f(alpha) = q CLa alpha + T(alpha) sin(alpha) - N: increasing on [0, pi/2)
  // whenever the thrust it needs is positive.
  auto f = [&](double alpha) { return q * cl_alpha_ * alpha + thrust_of(alpha) * std::sin(alpha) - normal; };
  auto df = [&](double alpha) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    return q * cl_alpha_ + 2.0 * kk * alpha * s / c + (along + kk * alpha * alpha) / (c * c);
  };
  double lo = 0.0, hi = kPi / 2.0 - 1e-6;
  const bool bracketed = f(lo) <= 0.0 && f(hi) >= 0.0;
  double alpha = normal / (q * cl_alpha_ + along);  // small-alpha guess (Eq. 10)
  if (!(alpha > lo && alpha < hi)) alpha = 0.5 * (lo + hi);
  bool converged = false;
  for (int iter = 0; iter < 200; ++iter) {
    const double value = f(alpha);
    if (std::fabs(value) <= 1e-13 * (1.0 + normal)) { converged = true; break; }
    if (bracketed) {
      if (value < 0) lo = alpha; else hi = alpha;
    }
    double next = alpha - value / df(alpha);
    if (bracketed && !(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bisect instead
    if (!std::isfinite(next)) break;
    if (std::fabs(next - alpha) <= 1e-16 * (1.0 + std::fabs(alpha))) { alpha = next; converged = true; break; }
    alpha = next;
  }
  u.alpha = alpha;
  u.thrust = thrust_of(alpha);
  // Judge convergence on Eq. 9 itself, the equation that matters.
  const SimplifiedControls back = simplified(v, gamma, u);
  const double err = std::fmax(std::fabs(back.a - target.a),
                               std::fmax(std::fabs(back.omega_gamma - target.omega_gamma),
                                         std::fabs(back.omega_psi - target.omega_psi)));
  const double scale = 1.0 + std::fabs(target.a) + std::fabs(target.omega_gamma) +
                       std::fabs(target.omega_psi);
  return (converged || err <= 1e-12 * scale) && err <= 1e-10 * scale && std::isfinite(err);
}

}  // namespace trajgen
