// The claims of docs/control_bounds.md, checked with the verifier's own
// inversion of Eq. 9 (generator/verify/flight_model.*): at one state,
// Table 4 keeps alpha in [0, alpha_max], |bank| <= bank_max and T >= 0;
// a <= a_hi* keeps T <= T_max (Table 4's a_hi does not); a >= a_lo* is
// exactly T >= 0.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verify/flight_model.hpp"

using namespace trajgen;

namespace {

struct Lcg {
  unsigned long long state;
  double operator()(double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

// A value of [lo, hi]: an end a quarter of the time each, else uniform.
double pick(Lcg& u, double lo, double hi) {
  const double r = u(0, 1);
  if (r < 0.25) return lo;
  if (r < 0.5) return hi;
  return u(lo, hi);
}

}  // namespace

TEST_CASE("Table 4 at a state bounds alpha, bank and T >= 0 of Eq. 9 at that state; a_hi* bounds T",
          "[verify][bounds]") {
  const Spec spec;  // bank_max = 45 deg: the Table 4 proof needs bank_max >= 45 deg
  const FlightModel model(spec);
  const auto& cb = spec.control_bounds;
  const auto& sb = spec.state_bounds;
  Lcg u{2024};
  int inside_star = 0, beyond_star = 0;
  double worst_alpha = 0, worst_bank = 0, lowest_thrust = 1e9, highest_star_thrust = 0;
  double highest_table4_thrust = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double v = pick(u, sb.v.lo, sb.v.hi), gamma = pick(u, sb.gamma.lo, sb.gamma.hi);
    const Table4Bounds b = model.table4(v, gamma);
    const double wg = pick(u, b.omega_gamma.lo, b.omega_gamma.hi);
    const double wp = pick(u, b.omega_psi.lo, b.omega_psi.hi);
    const double a_star = model.thrust_limited_a(v, gamma, wg, wp).hi;
    // a anywhere in Table 4's interval, a_hi* included when it lies inside
    const double a = u(0, 1) < 0.3 && a_star >= b.a.lo ? a_star : pick(u, b.a.lo, b.a.hi);
    OriginalControls c;
    INFO("v " << v << " gamma " << gamma << " a " << a << " wg " << wg << " wp " << wp);
    REQUIRE(model.invert(v, gamma, {a, wg, wp}, c));
    CHECK(c.alpha >= 0.0);
    CHECK(c.alpha <= cb.alpha.hi + 1e-12);
    CHECK(std::fabs(c.bank) <= cb.bank.hi + 1e-12);
    CHECK(c.thrust >= -1e-12);
    worst_alpha = std::max(worst_alpha, c.alpha);
    worst_bank = std::max(worst_bank, std::fabs(c.bank));
    lowest_thrust = std::min(lowest_thrust, c.thrust);
    highest_table4_thrust = std::max(highest_table4_thrust, c.thrust);
    if (a <= a_star) {
      ++inside_star;
      CHECK(c.thrust <= cb.thrust.hi + 1e-12);
      highest_star_thrust = std::max(highest_star_thrust, c.thrust);
    } else {
      ++beyond_star;
    }
  }
  std::printf("Table 4 box: alpha <= %.6f (max %.6f), |bank| <= %.6f (max %.6f), T >= %.3g; "
              "T up to %.4f N (T_max %.4f); under a_hi*: T up to %.6f N (%d of %d draws)\n",
              worst_alpha, cb.alpha.hi, worst_bank, cb.bank.hi, lowest_thrust, highest_table4_thrust,
              cb.thrust.hi, highest_star_thrust, inside_star, inside_star + beyond_star);
  CHECK(inside_star > 5000);
  CHECK(beyond_star > 1000);
  // Table 4's own a_hi is not enough: some draw in its box needs more than T_max.
  CHECK(highest_table4_thrust > cb.thrust.hi + 0.1);
  // a_hi* is sharp where alpha reaches abar, i.e. where the thrust's normal
  // part vanishes: it is within 1% of T_max at a = a_hi*.
  CHECK(highest_star_thrust > 0.99 * cb.thrust.hi);
  // The bank limit is reached (at omega_gamma_lo, |omega_psi| = hi); alpha's
  // is not: omega_gamma_hi carries a cos(bank_max) that the bank at that
  // corner does not use up, so alpha stays near alpha_max cos(45 deg).
  CHECK(worst_bank > cb.bank.hi - 1e-9);
  CHECK(worst_alpha > 0.7 * cb.alpha.hi);
}

TEST_CASE("steepest steady climb at 10 m/s: tightened a_hi, a_hi*, exact thrust", "[verify][bounds]") {
  // Steady straight climb: a = omega_gamma = omega_psi = 0. The steepest gamma
  // each bound allows (bisection), against the exact limit T(Eq. 9) = T_max.
  const Spec spec;
  const FlightModel model(spec);
  const auto& veh = spec.vehicle;
  const double pi = 3.14159265358979323846, v = 10.0, T_max = spec.control_bounds.thrust.hi;
  const double alpha_max = spec.control_bounds.alpha.hi;
  const double K = 1.0 / (pi * veh.wingspan * veh.wingspan / veh.wing_area * veh.oswald_efficiency);
  const double q = 0.5 * veh.air_density * v * v * veh.wing_area;
  auto steepest = [&](auto allows) {
    double lo = 0.0, hi = pi / 2 - 1e-9;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (allows(mid) ? lo : hi) = mid;
    }
    return lo;
  };
  // The old rule (before issue 8): T_max cos(alpha_max) less the induced drag at alpha_max.
  const double old_rule = steepest([&](double g) {
    return T_max * std::cos(alpha_max) - q * (veh.cd0 + K * veh.cl_alpha * veh.cl_alpha * alpha_max * alpha_max) -
               veh.mass * veh.gravity * std::sin(g) >= 0.0;
  });
  const double star = steepest([&](double g) { return model.thrust_limited_a(v, g, 0.0, 0.0).hi >= 0.0; });
  const double exact = steepest([&](double g) {
    OriginalControls c;
    return model.invert(v, g, {0.0, 0.0, 0.0}, c) && c.thrust <= T_max;
  });
  const double table4 = steepest([&](double g) { return model.table4(v, g).a.hi >= 0.0; });
  std::printf("steepest steady climb at v = 10 m/s [deg]: old tightened a_hi %.3f, a_hi* %.3f, "
              "exact (T = T_max) %.3f, Table 4 a_hi %.3f\n",
              old_rule * 180 / pi, star * 180 / pi, exact * 180 / pi, table4 * 180 / pi);
  CHECK(old_rule < star);
  CHECK(star <= exact);
  CHECK(exact < table4);  // Table 4 allows climbs the vehicle cannot fly
  CHECK(star > exact - 0.5 * pi / 180);  // a_hi* loses less than half a degree here
}

TEST_CASE("a >= a_lo* is exactly T >= 0 of Eq. 9 at that state", "[verify][bounds]") {
  // Below Table 4's a_lo, where the induced drag alone slows the vehicle:
  // the thrust recovered at a = a_lo* is 0, above it positive, below negative.
  const Spec spec;
  const FlightModel model(spec);
  const auto& sb = spec.state_bounds;
  Lcg u{77};
  int below = 0, above = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double v = u(sb.v.lo, sb.v.hi), gamma = u(sb.gamma.lo, sb.gamma.hi);
    const Table4Bounds b = model.table4(v, gamma);
    const double wg = u(b.omega_gamma.lo, b.omega_gamma.hi), wp = u(b.omega_psi.lo, b.omega_psi.hi);
    const Interval lim = model.thrust_limited_a(v, gamma, wg, wp);
    CHECK(lim.lo <= b.a.lo);  // never stricter than Table 4
    OriginalControls c;
    INFO("v " << v << " gamma " << gamma << " wg " << wg << " wp " << wp);
    REQUIRE(model.invert(v, gamma, {lim.lo, wg, wp}, c));
    CHECK(std::fabs(c.thrust) <= 1e-9);
    const double da = u(1e-3, 0.5);
    REQUIRE(model.invert(v, gamma, {lim.lo + da, wg, wp}, c));
    CHECK(c.thrust > 0.0);
    ++above;
    if (model.invert(v, gamma, {lim.lo - da, wg, wp}, c)) {
      CHECK(c.thrust < 0.0);
      ++below;
    }
  }
  CHECK(below > 1000);
  CHECK(above == 5000);
}
