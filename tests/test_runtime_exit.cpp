// The exit half-space of the SCP's clearance rows (tg_clearance_exit): the
// exit point lies on the level set, the normal is its unit outward normal,
// and every point of the half-space clears the obstacle (the QP relies on
// that: the half-space is a conservative model of "outside").
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include "test_runtime_support.hpp"

TEST_CASE("exit half-space: on the level set, unit normal, conservative", "[runtime]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), axis(5.0, 15.0), expo(2.0, 10.0);
  const double level = 0.7001;
  int exits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    tg_obstacle o{};
    for (int k = 0; k < 3; ++k) {
      o.center[k] = 10.0 * unit(rng);
      o.semi_axes[k] = axis(rng);
      o.exponents[k] = expo(rng);
      o.velocity[k] = trial % 2 ? 3.0 * unit(rng) : 0.0;
    }
    const double t = 2.0;
    double p[3], u[3], len = 0.0;
    for (int k = 0; k < 3; ++k) {  // a point inside, at time t
      p[k] = o.center[k] + o.velocity[k] * t + 0.6 * o.semi_axes[k] * unit(rng);
      u[k] = unit(rng);
      len += u[k] * u[k];
    }
    len = std::sqrt(len);
    for (double& c : u) c /= len;
    REQUIRE(tg_obstacle_clearance(&o, p, t, nullptr) < level);
    double q[3], n[3];
    REQUIRE(tg_clearance_exit(&o, p, t, u, level, q, n) == 1);
    ++exits;
    const double hq = tg_obstacle_clearance(&o, q, t, nullptr);
    CHECK(hq >= level);         // the end kept is outside or on the surface
    CHECK(hq <= level + 1e-6);  // and on it to bisection accuracy
    CHECK(std::fabs(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1.0) <= 1e-12);
    double inward = 0.0;  // p is behind the tangent plane
    for (int k = 0; k < 3; ++k) inward += n[k] * (q[k] - p[k]);
    CHECK(inward > 0.0);
    for (int s = 0; s < 50; ++s) {  // random points of the half-space n.(x - q) >= 0
      double x[3], d = 0.0;
      for (int k = 0; k < 3; ++k) x[k] = q[k] + 20.0 * unit(rng);
      for (int k = 0; k < 3; ++k) d += n[k] * (x[k] - q[k]);
      if (d < 0.0)
        for (int k = 0; k < 3; ++k) x[k] -= 2.0 * d * n[k];  // mirror into the half-space
      CHECK(tg_obstacle_clearance(&o, x, t, nullptr) >= level - 1e-9);
    }
  }
  CHECK(exits == 300);
}
