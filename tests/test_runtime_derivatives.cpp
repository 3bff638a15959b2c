// Finite-difference checks of every derivative the runtime's SCP model uses
// (runtime/tg_model.h), at random points, with central differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include "test_runtime_support.hpp"

namespace {

tg_params params() {
  tg_params p{};
  p.n_points = 30;
  p.mass = 0.553; p.air_density = 1.225; p.wing_area = 0.2135; p.gravity = 9.81;
  p.cd0 = 0.03; p.cl_alpha = 4.2; p.k_induced = 0.045;
  p.alpha_max = 0.2617993877991494; p.bank_max = 0.7853981633974483; p.thrust_max = 3.7975;
  p.gamma_lo = -0.7853981633974483; p.gamma_hi = 0.7853981633974483;
  p.kappa = 0.7; p.beta = 0.1; p.eta = 0.1; p.robustness = 0.1;
  p.eps_s = 0.7; p.eps_c = 0.4;
  return p;
}

// Relative agreement of an analytic and a central-difference derivative.
void check_derivative(double analytic, double numeric, double scale) {
  INFO("analytic " << analytic << " numeric " << numeric);
  CHECK(std::fabs(analytic - numeric) <= 1e-6 * (scale + std::fabs(numeric)));
}

}  // namespace

TEST_CASE("segment constraint Jacobian matches finite differences", "[runtime]") {
  const tg_params prm = params();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const bool first = trial % 4 == 0;
    double x[TG_SEG_LOCALS];
    // P_{i-2}, P_{i-1}, P_i roughly 3 m apart along x, speeds in [8, 12]
    for (int k = 0; k < 3; ++k) {
      x[TG_L_PREV2 + k] = (k == 0 ? 0.0 : 0.0) + u(rng);
      x[TG_L_PREV + k] = (k == 0 ? 3.0 : 0.0) + u(rng);
      x[TG_L_CUR + k] = (k == 0 ? 6.0 : 0.0) + u(rng);
    }
    x[TG_L_VPREV] = 10.0 + 2.0 * u(rng);
    x[TG_L_VCUR] = 10.0 + 2.0 * u(rng);
    const double g0 = 0.1 * u(rng), p0 = 0.3 * u(rng);
    auto eval = [&](const double* y, double g[TG_SEG_ROWS], double (*jac)[TG_SEG_LOCALS]) {
      tg_segment_constraints(&prm, first ? nullptr : &y[TG_L_PREV2], &y[TG_L_PREV], &y[TG_L_CUR],
                             y[TG_L_VPREV], y[TG_L_VCUR], g0, p0, g, jac, nullptr);
    };
    double g[TG_SEG_ROWS], jac[TG_SEG_ROWS][TG_SEG_LOCALS];
    eval(x, g, jac);
    for (int l = 0; l < TG_SEG_LOCALS; ++l) {
      if (first && l < 3) continue;
      const double h = 1e-6;
      double xp[TG_SEG_LOCALS], xm[TG_SEG_LOCALS], gp[TG_SEG_ROWS], gm[TG_SEG_ROWS];
      std::copy(x, x + TG_SEG_LOCALS, xp);
      std::copy(x, x + TG_SEG_LOCALS, xm);
      xp[l] += h;
      xm[l] -= h;
      eval(xp, gp, nullptr);
      eval(xm, gm, nullptr);
      for (int r = 0; r < TG_SEG_ROWS; ++r) {
        INFO("trial " << trial << " row " << r << " local " << l);
        check_derivative(jac[r][l], (gp[r] - gm[r]) / (2 * h), 1e-3);
      }
    }
  }
}

TEST_CASE("spacing gradient matches finite differences", "[runtime]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    double p[9], grad[9];
    for (double& v : p) v = u(rng);
    tg_spacing(&p[0], &p[3], &p[6], grad);
    for (int l = 0; l < 9; ++l) {
      double q[9];
      std::copy(p, p + 9, q);
      const double h = 1e-5;
      q[l] += h;
      const double fp = tg_spacing(&q[0], &q[3], &q[6], nullptr);
      q[l] -= 2 * h;
      const double fm = tg_spacing(&q[0], &q[3], &q[6], nullptr);
      check_derivative(grad[l], (fp - fm) / (2 * h), 1e-6);
    }
  }
}

TEST_CASE("clearance and robustness gradients match finite differences", "[runtime]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    tg_obstacle o{};
    for (int k = 0; k < 3; ++k) {
      o.center[k] = 40.0 * u(rng);
      o.semi_axes[k] = 5.0 + 10.0 * u(rng);
      o.exponents[k] = 2.0 + 8.0 * u(rng);
      o.velocity[k] = 3.0 * (u(rng) - 0.5);
    }
    const double t = 5.0 * u(rng);
    double p[3];
    // from deep inside to far outside
    const double reach = 0.2 + 2.5 * u(rng);
    for (int k = 0; k < 3; ++k)
      p[k] = o.center[k] + o.velocity[k] * t + reach * o.semi_axes[k] * (2.0 * u(rng) - 1.0);
    double gh[3], gr[3], hr[9];
    const double h0 = tg_obstacle_clearance(&o, p, t, gh);
    const double r0 = tg_robustness(0.1, h0, gh, gr, hr);
    REQUIRE(std::isfinite(h0));
    REQUIRE(std::isfinite(r0));
    for (int k = 0; k < 3; ++k) {
      const double step = 1e-6 * o.semi_axes[k];
      double q[3] = {p[0], p[1], p[2]};
      q[k] += step;
      double ghp[3];
      const double hp = tg_obstacle_clearance(&o, q, t, ghp);
      const double rp = tg_robustness(0.1, hp, ghp, nullptr, nullptr);
      q[k] -= 2 * step;
      double ghm[3];
      const double hm = tg_obstacle_clearance(&o, q, t, ghm);
      const double rm = tg_robustness(0.1, hm, ghm, nullptr, nullptr);
      INFO("trial " << trial << " h " << h0 << " axis " << k);
      check_derivative(gh[k], (hp - hm) / (2 * step), 1e-3);
      check_derivative(gr[k], (rp - rm) / (2 * step), 1e-3);
    }
    // the Hessian part is PSD: v' H v >= 0 for random v
    for (int rep = 0; rep < 3; ++rep) {
      double v[3] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, q = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) q += v[a] * hr[3 * a + b] * v[b];
      CHECK(q >= -1e-12 * (1 + std::fabs(hr[0]) + std::fabs(hr[4]) + std::fabs(hr[8])));
    }
  }
}

TEST_CASE("robustness term: exact outside, bounded and C1 across S = 1", "[runtime]") {
  const double g[3] = {1.0, 0.0, 0.0};
  // exact where feasible: h >= eps_s
  for (double h : {0.7, 1.0, 3.0, 20.0})
    CHECK(tg_robustness(0.1, h, g, nullptr, nullptr) == Approx(0.1 * std::expm1(std::exp(-h))).epsilon(1e-14));
  // finite deep inside (S = 1e-300) and far away
  CHECK(std::isfinite(tg_robustness(0.1, -690.0, g, nullptr, nullptr)));
  CHECK(tg_robustness(0.1, 800.0, g, nullptr, nullptr) == 0.0);
  // value and slope agree across h = 0
  double gl[3], gu[3];
  const double lo = tg_robustness(0.1, -1e-9, g, gl, nullptr), hi = tg_robustness(0.1, 1e-9, g, gu, nullptr);
  CHECK(lo == Approx(hi).epsilon(1e-7));
  CHECK(gl[0] == Approx(gu[0]).epsilon(1e-6));
}

TEST_CASE("segment time and clearance rate match finite differences", "[runtime]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    double x[8] = {u(rng), u(rng), 10 + u(rng), 3 + u(rng), u(rng), 10 + u(rng), 10 + 2 * u(rng), 10 + 2 * u(rng)};
    double grad[8];
    tg_segment_time(&x[0], &x[3], x[6], x[7], grad);
    for (int l = 0; l < 8; ++l) {
      double y[8];
      std::copy(x, x + 8, y);
      const double h = 1e-6;
      y[l] += h;
      const double fp = tg_segment_time(&y[0], &y[3], y[6], y[7], nullptr);
      y[l] -= 2 * h;
      const double fm = tg_segment_time(&y[0], &y[3], y[6], y[7], nullptr);
      check_derivative(grad[l], (fp - fm) / (2 * h), 1e-6);
    }
    // moving obstacle: d h(p, t) / dt and d r / dt through the same rule
    tg_obstacle o{};
    for (int k = 0; k < 3; ++k) {
      o.center[k] = 5 * u(rng);
      o.semi_axes[k] = 6 + 2 * u(rng);
      o.exponents[k] = 4 + 2 * u(rng);
      o.velocity[k] = 3 * u(rng);
    }
    const double p[3] = {4 * u(rng), 4 * u(rng), 4 * u(rng)}, t = 1 + u(rng), dt = 1e-6;
    double gh[3], gr[3];
    const double h0 = tg_obstacle_clearance(&o, p, t, gh);
    tg_robustness(0.1, h0, gh, gr, nullptr);
    double g1[3], g2[3];
    const double hp = tg_obstacle_clearance(&o, p, t + dt, g1), hm = tg_obstacle_clearance(&o, p, t - dt, g2);
    check_derivative(tg_clearance_rate(&o, gh), (hp - hm) / (2 * dt), 1e-3);
    const double rp = tg_robustness(0.1, hp, g1, nullptr, nullptr), rm = tg_robustness(0.1, hm, g2, nullptr, nullptr);
    check_derivative(tg_clearance_rate(&o, gr), (rp - rm) / (2 * dt), 1e-3);
  }
}
