// Finite-difference checks of every derivative the runtime's SCP model uses
// (runtime/tg_model.h), at random points, with central differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include "test_runtime_support.hpp"
#include "verify/flight_model.hpp"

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

// The segment's quantities, recomputed here from Eqs. 14-18 so the test can
// tell which branch of max(end, mid) each row took.
struct SegmentState {
  double acc, wg, wp, gamma, gbar, vb, vbar;
};
SegmentState segment_state(const double* y, bool first, double g0, double p0) {
  const double* a = &y[TG_L_PREV];
  const double* b = &y[TG_L_CUR];
  tg_segment_geom cur, prv{};
  tg_segment_geometry(a, b, &cur);
  if (!first) {
    tg_segment_geometry(&y[TG_L_PREV2], a, &prv);
  } else {
    prv.gamma = g0;
    prv.psi = p0;
  }
  const double va = y[TG_L_VPREV], vb = y[TG_L_VCUR], k = (va + vb) / (2 * cur.ds);
  return {(vb * vb - va * va) / (2 * cur.ds), (cur.gamma - prv.gamma) * k,
          tg_wrap_angle(cur.psi - prv.psi) * k, cur.gamma, 0.5 * (cur.gamma + prv.gamma), vb,
          0.5 * (va + vb)};
}

TEST_CASE("segment rows are max(Table 4 at the end, bounds at the midpoint)", "[runtime]") {
  // Rows 2..7 of tg_segment_constraints equal the larger of the end-state
  // Table 4 row and the midpoint row with a_lo*, a_hi*; both branches of every row
  // are met, and the Jacobian matches finite differences in each, first
  // segment (prev == NULL, gamma_0 given) included.
  const tg_params prm = params();
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int branch[2][2][6] = {};  // [first][mid][row - 2]
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const bool first = trial % 3 == 0;
    double x[TG_SEG_LOCALS];
    // steep changes of path angle and speed now and then, so that the end
    // and midpoint states differ enough for either branch to win
    const double spread = trial % 2 ? 1.5 : 0.5;
    for (int k = 0; k < 3; ++k) {
      x[TG_L_PREV2 + k] = spread * u(rng);
      x[TG_L_PREV + k] = (k == 0 ? 3.0 : 0.0) + spread * u(rng);
      x[TG_L_CUR + k] = (k == 0 ? 6.0 : 0.0) + spread * u(rng);
    }
    x[TG_L_VPREV] = 10.0 + 2.0 * u(rng);
    x[TG_L_VCUR] = 10.0 + 2.0 * u(rng);
    const double g0 = 0.4 * u(rng), p0 = 0.3 * u(rng);
    auto eval = [&](const double* y, double g[TG_SEG_ROWS], double (*jac)[TG_SEG_LOCALS]) {
      tg_segment_constraints(&prm, first ? nullptr : &y[TG_L_PREV2], &y[TG_L_PREV], &y[TG_L_CUR],
                             y[TG_L_VPREV], y[TG_L_VCUR], g0, p0, g, jac, nullptr);
    };
    double g[TG_SEG_ROWS], jac[TG_SEG_ROWS][TG_SEG_LOCALS];
    eval(x, g, jac);
    const SegmentState s = segment_state(x, first, g0, p0);
    tg_state_rows end, mid;
    tg_control_rows(&prm, s.vb, s.gamma, s.acc, s.wg, s.wp, 0, &end);
    tg_control_rows(&prm, s.vbar, s.gbar, s.acc, s.wg, s.wp, 1, &mid);
    bool use_mid[6], clear_of_kink[6];
    for (int r = 0; r < 6; ++r) {
      INFO("trial " << trial << " row " << r + 2);
      CHECK(g[2 + r] == std::max(end.g[r], mid.g[r]));
      use_mid[r] = mid.g[r] > end.g[r];
      // central differences must not straddle the kink of the max
      clear_of_kink[r] = std::fabs(mid.g[r] - end.g[r]) > 1e-4;
      if (clear_of_kink[r]) ++branch[first][use_mid[r]][r];
    }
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
        if (r >= 2 && !clear_of_kink[r - 2]) continue;
        INFO("trial " << trial << " row " << r << " local " << l << " first " << first
                      << " mid " << (r >= 2 && use_mid[r - 2]));
        // rows of size ~10 lose ~1e-9 to rounding in (g+ - g-) / 2h
        check_derivative(jac[r][l], (gp[r] - gm[r]) / (2 * h), 1e-2);
        ++checked;
      }
    }
  }
  for (int f = 0; f < 2; ++f)
    for (int m = 0; m < 2; ++m)
      for (int r = 0; r < 6; ++r) {
        INFO("first " << f << " mid " << m << " row " << r + 2);
        CHECK(branch[f][m][r] >= 10);
      }
  CHECK(checked > 100000);
}

TEST_CASE("control rows' partials match finite differences, both thrust bounds", "[runtime]") {
  const tg_params prm = params();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double v = 8 + 4 * u(rng), gamma = -0.7 + 1.4 * u(rng), acc = -2 + 4 * u(rng);
    const double wg = -0.5 + 1.5 * u(rng), wp = -0.5 + u(rng);
    const int exact = trial % 2;
    tg_state_rows o, p, m;
    tg_control_rows(&prm, v, gamma, acc, wg, wp, exact, &o);
    const double h = 1e-6;
    const double base[4] = {v, gamma, wg, wp};
    for (int d = 0; d < 4; ++d) {
      double xp[4], xm[4];
      std::copy(base, base + 4, xp);
      std::copy(base, base + 4, xm);
      xp[d] += h;
      xm[d] -= h;
      tg_control_rows(&prm, xp[0], xp[1], acc, xp[2], xp[3], exact, &p);
      tg_control_rows(&prm, xm[0], xm[1], acc, xm[2], xm[3], exact, &m);
      const double* an[4] = {o.d_v, o.d_gamma, o.d_wg, o.d_wp};
      for (int r = 0; r < 6; ++r) {
        INFO("trial " << trial << " exact " << exact << " row " << r + 2 << " wrt " << d);
        check_derivative(an[d][r], (p.g[r] - m.g[r]) / (2 * h), 1e-3);
      }
    }
    // d/d acc: -1 on row 2, +1 on row 3, 0 elsewhere
    tg_control_rows(&prm, v, gamma, acc + 1.0, wg, wp, exact, &p);
    CHECK(p.g[0] - o.g[0] == Approx(-1.0).epsilon(1e-9));
    CHECK(p.g[1] - o.g[1] == Approx(1.0).epsilon(1e-9));
    for (int r = 2; r < 6; ++r) CHECK(p.g[r] == o.g[r]);
  }
}

TEST_CASE("the runtime's a_lo*, a_hi* agree with the verifier's own", "[runtime]") {
  // Two codes of docs/control_bounds.md's bounds: tg_control_rows (rows 2, 3
  // with exact_thrust) and FlightModel::thrust_limited_a; Table 4 rows alike.
  const trajgen::Spec spec = rt_test::default_spec();
  const trajgen::FlightModel model(spec);
  tg_params prm = params();
  prm.k_induced = 1.0 / (3.14159265358979323846 * spec.vehicle.wingspan * spec.vehicle.wingspan /
                         spec.vehicle.wing_area * spec.vehicle.oswald_efficiency);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double v = 8 + 4 * u(rng), gamma = -0.78 + 1.56 * u(rng), acc = -2 + 4 * u(rng);
    const double wg = -0.5 + 1.5 * u(rng), wp = -0.5 + u(rng);
    tg_state_rows star, t4;
    tg_control_rows(&prm, v, gamma, acc, wg, wp, 1, &star);
    tg_control_rows(&prm, v, gamma, acc, wg, wp, 0, &t4);
    const trajgen::Table4Bounds b = model.table4(v, gamma);
    INFO("trial " << trial);
    const trajgen::Interval thrust = model.thrust_limited_a(v, gamma, wg, wp);
    CHECK(acc - star.g[1] == Approx(thrust.hi).margin(1e-12));
    CHECK(star.g[0] + acc == Approx(thrust.lo).margin(1e-12));
    CHECK(acc - t4.g[1] == Approx(b.a.hi).margin(1e-12));
    CHECK(t4.g[0] + acc == Approx(b.a.lo).margin(1e-12));
    CHECK(t4.g[2] + wg == Approx(b.omega_gamma.lo).margin(1e-12));
    CHECK(wg - t4.g[3] == Approx(b.omega_gamma.hi).margin(1e-12));
    CHECK(t4.g[4] + wp == Approx(b.omega_psi.lo).margin(1e-12));
    CHECK(wp - t4.g[5] == Approx(b.omega_psi.hi).margin(1e-12));
    for (int r = 2; r < 6; ++r) CHECK(star.g[r] == t4.g[r]);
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
