// The metric standoff (spec "standoff", docs/scp_subproblem.md "Standoff"):
// the clearance level it gives each obstacle keeps every point with h >= the
// level at least `standoff` metres from the body, and the C runtime and the
// host compute the same level (a solve with one: test_cli_standoff.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include "test_runtime_support.hpp"

using namespace trajgen;

namespace {

Obstacle random_obstacle(std::mt19937_64& rng, bool equal_exponents) {
  std::uniform_real_distribution<double> ax(0.5, 15), ex(2, 10);
  Obstacle o;
  const double p = ex(rng);
  for (int k = 0; k < 3; ++k) {
    o.semi_axes[k] = ax(rng);
    o.exponents[k] = equal_exponents ? p : ex(rng);
  }
  return o;
}

tg_obstacle to_c(const Obstacle& o) {
  tg_obstacle c{};
  for (int k = 0; k < 3; ++k) {
    c.center[k] = o.center[k];
    c.semi_axes[k] = o.semi_axes[k];
    c.exponents[k] = o.exponents[k];
  }
  return c;
}

}  // namespace

TEST_CASE("h >= the standoff level keeps the standoff from the body", "[runtime][standoff]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1), frac(0, 1), dist(0.05, 5);
  for (int trial = 0; trial < 4000; ++trial) {
    const Obstacle o = random_obstacle(rng, trial % 2 == 0);
    const double d = dist(rng), level = clearance_level(o, 1e-9, d);
    // a point of the body's surface: a random direction scaled onto S = 1
    std::array<double, 3> u{unit(rng), unit(rng), unit(rng)}, y{};
    // S(t u) is increasing in t: bisect for S = 1
    double lo = 0, hi = 1;
    while (superellipsoid_level(o, {hi * u[0], hi * u[1], hi * u[2]}, 0) < 1) hi *= 2;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (superellipsoid_level(o, {mid * u[0], mid * u[1], mid * u[2]}, 0) < 1 ? lo : hi) = mid;
    }
    for (int k = 0; k < 3; ++k) y[k] = lo * u[k];
    // any point within d of it lies at h <= level, so h >= level means >= d away
    std::array<double, 3> w{unit(rng), unit(rng), unit(rng)};
    const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double r = d * frac(rng);
    std::array<double, 3> x{};
    for (int k = 0; k < 3; ++k) x[k] = y[k] + r * w[k] / wn;
    INFO("trial " << trial << " d " << d << " level " << level);
    CHECK(obstacle_clearance(o, x, 0) <= level + 1e-12);
  }
  // and the level is not loose where it need not be: equal exponents, the
  // point d beyond the body along its smallest semi-axis sits exactly on it
  Obstacle o;
  o.semi_axes = {3, 7, 5};
  o.exponents = {4, 4, 4};
  const double d = 1.5;
  CHECK(obstacle_clearance(o, {3 + d, 0, 0}, 0) == Approx(clearance_level(o, 1e-9, d)).epsilon(1e-12));
}

TEST_CASE("the runtime and the host give the same level", "[runtime][standoff]") {
  std::mt19937_64 rng(9);
  tg_params prm{};
  prm.eps_s = 0.7;
  for (int trial = 0; trial < 2000; ++trial) {
    const Obstacle o = random_obstacle(rng, trial % 3 == 0);
    prm.standoff = trial % 5 == 0 ? 0.0 : 0.01 * trial;
    const tg_obstacle c = to_c(o);
    CHECK(tg_clearance_level(&prm, &c) == clearance_level(o, prm.eps_s, prm.standoff));
  }
  prm.standoff = 0.0;
  const tg_obstacle c = to_c(random_obstacle(rng, false));
  CHECK(tg_clearance_level(&prm, &c) == 0.7);  // no standoff: the paper's eps_s exactly
}
