// RK45 on cases with known answers, and Ad of trimmed flight.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "test_verify_helpers.hpp"
#include "verify/flight_model.hpp"
#include "verify/rk45.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

TEST_CASE("RK45 integrates an exponential to its tolerance", "[verify][rk45]") {
  Rk45State y{1, 1, 0, 0, 0, 0};
  const Rk45Rhs f = [](double, const Rk45State& s) { return Rk45State{s[0], -2 * s[1], 1, 0, 0, 0}; };
  const Rk45Result r = integrate_rk45(f, 0.0, 3.0, y);
  REQUIRE(r.ok);
  CHECK(std::fabs(y[0] - std::exp(3.0)) <= 1e-8 * std::exp(3.0));
  CHECK(std::fabs(y[1] - std::exp(-6.0)) <= 1e-10);
  CHECK(std::fabs(y[2] - 3.0) <= 1e-12);
}

TEST_CASE("RK45 on Eq. 1: trimmed level flight stays straight and level", "[verify][rk45]") {
  const Spec spec;
  const FlightModel model(spec);
  OriginalControls u;
  REQUIRE(model.invert(10.0, 0.0, {0, 0, 0}, u));
  Rk45State y{0, 0, 10, 10, 0, 0};
  const Rk45Rhs f = [&](double, const Rk45State& s) { return model.derivative(s, u); };
  REQUIRE(integrate_rk45(f, 0.0, 5.0, y).ok);
  CHECK(std::fabs(y[0] - 50.0) <= 1e-8);
  CHECK(std::fabs(y[1]) <= 1e-8);
  CHECK(std::fabs(y[2] - 10.0) <= 1e-8);
  CHECK(std::fabs(y[3] - 10.0) <= 1e-8);
}

TEST_CASE("RK45 on Eq. 1: a steady level turn is a circle", "[verify][rk45]") {
  const Spec spec;
  const FlightModel model(spec);
  const double v = 10.0, omega = 0.3, radius = v / omega, t_end = 6.0;
  OriginalControls u;
  REQUIRE(model.invert(v, 0.0, {0, 0, omega}, u));
  CHECK(u.bank > 0.0);
  Rk45State y{0, 0, 10, v, 0, 0};
  const Rk45Rhs f = [&](double, const Rk45State& s) { return model.derivative(s, u); };
  REQUIRE(integrate_rk45(f, 0.0, t_end, y).ok);
  CHECK(std::fabs(y[0] - radius * std::sin(omega * t_end)) <= 1e-8);
  CHECK(std::fabs(y[1] - radius * (1 - std::cos(omega * t_end))) <= 1e-8);
  CHECK(std::fabs(y[2] - 10.0) <= 1e-8);
  CHECK(std::fabs(y[5] - omega * t_end) <= 1e-8);
}

TEST_CASE("Ad of a straight line at trim is ~0, of a curve small but not 0", "[verify][rk45]") {
  Spec spec;
  Scenario sc;
  sc.v0 = 9.0;
  const Trajectory line = verify_test::straight_line(spec, sc, 9.0);
  const VerifyReport r = verify_trajectory(spec, sc, line);
  REQUIRE(r.flyability.computed);
  REQUIRE(r.flyability.integration_ok);
  CHECK(r.flyability.mean_deviation < 1e-7);
  CHECK(r.flyability.max_deviation < 1e-7);

  const Trajectory curve = verify_test::gentle_curve(spec, Scenario{});
  const VerifyReport rc = verify_trajectory(spec, Scenario{}, curve);
  REQUIRE(rc.flyability.integration_ok);
  CHECK(rc.flyability.mean_deviation > 1e-4);
  CHECK(rc.flyability.mean_deviation < 2.0);
  CHECK(rc.flyability.max_deviation >= rc.flyability.mean_deviation);
}

TEST_CASE("Table 4's a_hi does not bound the thrust of the exact Eq. 9", "[verify][rk45]") {
  // Known gap of the paper's bounds (docs/verification.md): a_hi ignores the
  // induced drag and cos(alpha), so its exact inverse needs more than T_max.
  const Spec spec;
  const FlightModel model(spec);
  const Table4Bounds b = model.table4(10.0, 0.0);
  OriginalControls u;
  REQUIRE(model.invert(10.0, 0.0, {b.a.hi, 0, 0}, u));
  CHECK(u.thrust > spec.control_bounds.thrust.hi);
  // ... while the turn-rate bounds do keep alpha and bank inside theirs.
  REQUIRE(model.invert(10.0, 0.0, {0, b.omega_gamma.hi, b.omega_psi.hi}, u));
  CHECK(u.alpha <= spec.control_bounds.alpha.hi);
  CHECK(std::fabs(u.bank) <= spec.control_bounds.bank.hi);
}

TEST_CASE("RK45's continuous extension follows a steady level turn between the steps", "[verify][rk45]") {
  const Spec spec;
  const FlightModel model(spec);
  const double v = 10.0, omega = 0.3, radius = v / omega, t_end = 6.0;
  OriginalControls u;
  REQUIRE(model.invert(v, 0.0, {0, 0, omega}, u));
  const Rk45Rhs f = [&](double, const Rk45State& s) { return model.derivative(s, u); };
  std::vector<Rk45Step> steps;
  Rk45State y{0, 0, 10, v, 0, 0}, plain = y;
  REQUIRE(integrate_rk45(f, 0.0, t_end, y, {}, [&](const Rk45Step& s) { steps.push_back(s); }).ok);
  REQUIRE(integrate_rk45(f, 0.0, t_end, plain).ok);
  CHECK(y == plain);  // observing does not change the integration
  REQUIRE(steps.size() >= 2);
  CHECK(steps.front().t0 == 0.0);
  CHECK(std::fabs(steps.back().t0 + steps.back().h - t_end) < 1e-12);
  double worst = 0;
  for (const Rk45Step& s : steps)
    for (double theta : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const double t = s.t0 + theta * s.h;
      const Rk45State p = s.state_at(t);
      worst = std::max({worst, std::fabs(p[0] - radius * std::sin(omega * t)),
                        std::fabs(p[1] - radius * (1 - std::cos(omega * t))), std::fabs(p[5] - omega * t)});
    }
  // Measured: 28 steps of ~0.2 s, 2e-10 m at the step ends, 1.7e-8 m between
  // (1.5e-6 at tolerance 1e-8, 1.8e-10 at 1e-12: high order, so the
  // coefficients are right; d1 off by 1% leaves 2e-3 m).
  CHECK(worst < 5e-8);
  CHECK(steps.size() < 100);
}
