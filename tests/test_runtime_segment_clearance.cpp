// Segment clearance (runtime/tg_segment_clearance.h): the minimum search
// against brute-force sampling, the box screen against the same, the
// envelope gradient against finite differences, and solves whose segments
// must stay clear between the points, judged by dense sampling here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include "test_runtime_support.hpp"
extern "C" {
#include "tg_layout.h"
#include "tg_segment_clearance.h"
}

using namespace trajgen;

namespace {

tg_obstacle random_obstacle(std::mt19937_64& rng, bool moving) {
  std::uniform_real_distribution<double> c(-6, 6), ax(1, 6), ex(2, 10), vel(-4, 4);
  tg_obstacle o{};
  for (int k = 0; k < 3; ++k) {
    o.center[k] = c(rng);
    o.semi_axes[k] = ax(rng);
    o.exponents[k] = ex(rng);
    o.velocity[k] = moving ? vel(rng) : 0.0;
  }
  return o;
}

// The same time law, sampled: independent of the golden-section search.
double brute_min(const tg_obstacle& o, const double a[3], const double b[3], double ta, double tb,
                 double va, double vb, int samples) {
  double best = HUGE_VAL;
  for (int s = 0; s <= samples; ++s) {
    const double tau = double(s) / samples;
    const double v = std::sqrt(va * va + tau * (vb * vb - va * va));
    const double t = ta + (tb - ta) * tau * (va + vb) / (va + v);
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = a[k] + tau * (b[k] - a[k]);
    best = std::min(best, tg_obstacle_clearance(&o, p, t, nullptr));
  }
  return best;
}

// Smallest h - eps_s over every segment and obstacle of a trajectory, at
// the segments' own times, by dense sampling.
double worst_segment_margin(const CScenario& c, const std::vector<tg_point>& pts, double eps) {
  double worst = HUGE_VAL;
  for (size_t i = 1; i < pts.size(); ++i) {
    const double a[3] = {pts[i - 1].x, pts[i - 1].y, pts[i - 1].z};
    const double b[3] = {pts[i].x, pts[i].y, pts[i].z};
    const double vb = i + 1 == pts.size() ? pts[i - 1].v : pts[i].v;
    for (int j = 0; j < c.sc.n_obstacles; ++j)
      worst = std::min(worst, brute_min(c.sc.obstacles[j], a, b, pts[i - 1].t, pts[i].t,
                                        pts[i - 1].v, vb, 400) - eps);
  }
  return worst;
}

}  // namespace

TEST_CASE("time fraction of constant acceleration", "[runtime][segment]") {
  CHECK(tg_segment_time_fraction(8, 12, 0.0) == 0.0);
  CHECK(tg_segment_time_fraction(8, 12, 1.0) == Approx(1.0).epsilon(1e-15));
  CHECK(tg_segment_time_fraction(10, 10, 0.3) == Approx(0.3).epsilon(1e-15));
  // accelerating: the first half of the length takes more than half the time
  CHECK(tg_segment_time_fraction(8, 12, 0.5) > 0.5);
  CHECK(tg_segment_time_fraction(12, 8, 0.5) < 0.5);
}

TEST_CASE("the minimum search finds the sampled minimum", "[runtime][segment]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> p(-12, 12), v(8, 12), t(0, 5);
  int interior = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool moving = trial % 2 == 1;
    const tg_obstacle o = random_obstacle(rng, moving);
    const double a[3] = {p(rng), p(rng), p(rng)}, b[3] = {p(rng), p(rng), p(rng)};
    const double va = v(rng), vb = v(rng), ta = t(rng), tb = ta + t(rng);
    double tau = -1, grad[3];
    const double h = tg_segment_min_clearance(&o, a, b, ta, tb, va, vb, &tau, grad);
    const double brute = brute_min(o, a, b, ta, tb, va, vb, 4000);
    INFO("trial " << trial << " h " << h << " brute " << brute << " tau " << tau);
    REQUIRE(tau >= 0.0);
    REQUIRE(tau <= 1.0);
    // never above what dense sampling finds (to the sampling's own error)
    CHECK(h <= brute + 1e-9 * (1 + std::fabs(brute)));
    if (!moving) CHECK(h >= brute - 1e-3 * (1 + std::fabs(brute)));  // and not far below: it is a sample
    if (tau > 0.01 && tau < 0.99) ++interior;
  }
  CHECK(interior > 300);  // the draw exercises interior minima, not only end points
}

TEST_CASE("the box screen never skips a segment that comes near", "[runtime][segment]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> p(-20, 20), v(8, 12), t(0, 5), level(0.1, 2.0);
  int skipped = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const tg_obstacle o = random_obstacle(rng, trial % 2 == 1);
    const double a[3] = {p(rng), p(rng), p(rng)}, b[3] = {p(rng), p(rng), p(rng)};
    const double va = v(rng), vb = v(rng), ta = t(rng), tb = ta + t(rng), lv = level(rng);
    if (tg_segment_near(&o, a, b, ta, tb, lv, 0.0)) continue;
    ++skipped;
    INFO("trial " << trial);
    CHECK(brute_min(o, a, b, ta, tb, va, vb, 2000) > lv);
  }
  CHECK(skipped > 2000);  // the screen does skip
  const tg_obstacle far{{100, 0, 0}, {5, 5, 5}, {2, 2, 2}, {0, 0, 0}};
  const double nan = std::nan(""), a[3] = {0, 0, 0}, b[3] = {nan, 0, 0};
  CHECK(tg_segment_near(&far, a, b, 0, 1, 0.7, 0.0) == 1);  // NaN: never "clear"
}

TEST_CASE("the envelope gradient matches finite differences", "[runtime][segment]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> p(-9, 9);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 60; ++trial) {
    const tg_obstacle o = random_obstacle(rng, false);
    double a[3] = {p(rng), p(rng), p(rng)}, b[3] = {p(rng), p(rng), p(rng)};
    double tau, grad[3];
    const double h = tg_segment_min_clearance(&o, a, b, 0, 1, 10, 10, &tau, grad);
    if (!(tau > 0.05 && tau < 0.95) || !(h > 0.0)) continue;  // smooth where the minimum is interior
    ++checked;
    for (int end = 0; end < 2; ++end)
      for (int k = 0; k < 3; ++k) {
        double* x = end == 0 ? a : b;
        const double step = 1e-6, keep = x[k];
        x[k] = keep + step;
        const double up = tg_segment_min_clearance(&o, a, b, 0, 1, 10, 10, nullptr, nullptr);
        x[k] = keep - step;
        const double down = tg_segment_min_clearance(&o, a, b, 0, 1, 10, 10, nullptr, nullptr);
        x[k] = keep;
        const double fd = (up - down) / (2 * step);
        const double analytic = (end == 0 ? 1.0 - tau : tau) * grad[k];
        INFO("trial " << trial << " end " << end << " k " << k);
        CHECK(analytic == Approx(fd).margin(1e-5 * (1 + std::fabs(fd))));
      }
  }
  CHECK(checked >= 30);
}

TEST_CASE("a corner between two clear points is kept clear", "[runtime][segment]") {
  REQUIRE(TG_SEGMENT_SLOTS > 0);
  // A box-like obstacle (p = 10) whose corner reaches into the straight line:
  // the reference path's points straddle it, the segments cut it.
  Scenario s;  // the paper's start, goal and reference line
  Obstacle o;
  o.center = {50, 7.0, 10};
  o.semi_axes = {6, 6, 6};
  o.exponents = {10, 10, 10};
  s.obstacles.push_back(o);
  CScenario c = rt_test::to_c(s);
  std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
  std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  tg_solve_info info{};
  const int status = tg_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &c.sc, pts.data(),
                                   &info, nullptr, nullptr);
  REQUIRE(status == TG_STATUS_FEASIBLE);
  CHECK(worst_segment_margin(c, pts, TG_EPS_S) >= -1e-6);
}

TEST_CASE("Monte Carlo answers are clear along their segments", "[runtime][segment]") {
  const Spec spec = rt_test::default_spec();
  int feasible = 0;
  std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  for (int seed = 1; seed <= 40; ++seed) {
    const Scenario s = random_scenario_valid(static_cast<unsigned long long>(seed), spec);
    CScenario c = rt_test::to_c(s);
    std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
    tg_solve_info info{};
    if (tg_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &c.sc, pts.data(), &info,
                      nullptr, nullptr) != TG_STATUS_FEASIBLE)
      continue;
    ++feasible;
    INFO("seed " << seed);
    CHECK(worst_segment_margin(c, pts, TG_EPS_S) >= -1e-6);
  }
  CHECK(feasible >= 37);
}
