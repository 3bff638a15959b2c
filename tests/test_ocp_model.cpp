// The OCP's functions at the LGL nodes (runtime/tg_ocp_model.h), on the
// generator's grid (generator/ocp/lgl.hpp): Jacobians and gradients against
// central differences, and straight or polynomial flights whose defects
// vanish because D differentiates polynomials of degree <= N exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <random>
#include <vector>

#include "ocp/lgl.hpp"
#include "spec/ocp_spec.hpp"
#include "tg_ocp_model.h"

using trajgen::ocp::LglGrid;
using trajgen::ocp::lgl_grid;

namespace {

constexpr int NX = TG_OCP_NX, NU = TG_OCP_NU;

tg_lgl_grid view(const LglGrid& g) { return {g.n, g.nodes.data(), g.weights.data(), g.d.data()}; }

// Two obstacles by the path, one moving (so cost and clearance depend on t_f).
struct Scene {
  std::vector<tg_obstacle> obstacles;
  tg_scenario sc{};
  Scene() {
    obstacles.push_back({{50, 3, 12}, {10, 8, 6}, {2, 4, 2}, {0, 0, 0}});
    obstacles.push_back({{40, -12, 8}, {6, 6, 6}, {2, 2, 2}, {1.5, 1.0, -0.3}});
    sc.start[0] = 0; sc.start[1] = 0; sc.start[2] = 10; sc.start[3] = 8; sc.start[4] = 0; sc.start[5] = 0;
    sc.goal[0] = 100; sc.goal[1] = 0; sc.goal[2] = 10;
    sc.reference[0] = 0;
    sc.reference[1] = 10;
    sc.n_obstacles = static_cast<int>(obstacles.size());
    sc.obstacles = obstacles.data();
  }
};

// A wiggly flight near the obstacles: states and controls at the nodes.
void wiggly(const LglGrid& g, std::vector<double>& x, std::vector<double>& u, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int m = g.n + 1;
  x.assign(NX * m, 0.0);
  u.assign(NU * m, 0.0);
  for (int i = 0; i < m; ++i) {
    const double s = 0.5 * (g.nodes[i] + 1);
    x[NX * i + TG_OCP_X] = 100 * s + jitter(rng);
    x[NX * i + TG_OCP_Y] = 6 * std::sin(3 * s) + jitter(rng);
    x[NX * i + TG_OCP_Z] = 10 + 3 * std::sin(5 * s) + jitter(rng);
    x[NX * i + TG_OCP_V] = 9 + jitter(rng);
    x[NX * i + TG_OCP_GAMMA] = 0.2 * std::cos(4 * s) + jitter(rng);
    x[NX * i + TG_OCP_PSI] = 0.4 * std::sin(2 * s) + jitter(rng);
    for (int k = 0; k < NU; ++k) u[NU * i + k] = jitter(rng);
  }
}

bool close(double analytic, double fd) { return std::fabs(analytic - fd) <= 1e-6 * (1 + std::fabs(analytic)); }

}  // namespace

TEST_CASE("ocp dynamics: df/dX and df/dU against central differences", "[ocp][model]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> r(-1.5, 1.5);
  for (int c = 0; c < 200; ++c) {
    double x[NX] = {r(rng) * 50, r(rng) * 50, r(rng) * 20, 8 + 2 * r(rng), r(rng) * 0.5, r(rng) * 2};
    double u[NU] = {r(rng), r(rng), r(rng)};
    double f[NX], fx[NX * NX], fu[NX * NU];
    tg_ocp_dynamics(x, u, f, fx, fu);
    for (int j = 0; j < NX + NU; ++j) {
      double* z = j < NX ? &x[j] : &u[j - NX];
      const double z0 = *z, h = 1e-6 * (1 + std::fabs(z0));
      double fp[NX], fm[NX];
      *z = z0 + h;
      tg_ocp_dynamics(x, u, fp, nullptr, nullptr);
      *z = z0 - h;
      tg_ocp_dynamics(x, u, fm, nullptr, nullptr);
      *z = z0;
      for (int k = 0; k < NX; ++k) {
        const double analytic = j < NX ? fx[NX * k + j] : fu[NU * k + (j - NX)];
        INFO("case " << c << " df" << k << "/dz" << j);
        CHECK(close(analytic, (fp[k] - fm[k]) / (2 * h)));
      }
    }
  }
}

TEST_CASE("ocp defects: the Jacobian (D plus the node blocks) against central differences", "[ocp][model]") {
  std::mt19937_64 rng(5);
  for (int n : {4, 8, 30}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1, rows = NX * m, cols = NX * m + NU * m + 1;
    std::vector<double> x, u;
    wiggly(grid, x, u, rng);
    double tf = 11.3;
    // The Jacobian the way a QP would be filled: D_ij on X_{j,k}, then the node blocks.
    std::vector<double> jac(static_cast<std::size_t>(rows) * cols, 0.0);
    auto at = [&](int row, int col) -> double& { return jac[static_cast<std::size_t>(row) * cols + col]; };
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < NX; ++k) at(NX * i + k, NX * j + k) += grid.D(i, j);
      double jx[NX * NX], ju[NX * NU], jt[NX];
      tg_ocp_defect_node_jacobian(&x[NX * i], &u[NU * i], tf, jx, ju, jt);
      for (int k = 0; k < NX; ++k) {
        for (int l = 0; l < NX; ++l) at(NX * i + k, NX * i + l) += jx[NX * k + l];
        for (int l = 0; l < NU; ++l) at(NX * i + k, NX * m + NU * i + l) += ju[NU * k + l];
        at(NX * i + k, cols - 1) += jt[k];
      }
    }
    std::vector<double> dp(rows), dm(rows);
    int bad = 0;
    for (int col = 0; col < cols; ++col) {
      double* z = col < NX * m ? &x[col] : (col < cols - 1 ? &u[col - NX * m] : &tf);
      const double z0 = *z, h = 1e-6 * (1 + std::fabs(z0));
      *z = z0 + h;
      tg_ocp_defects(&g, x.data(), u.data(), tf, dp.data());
      *z = z0 - h;
      tg_ocp_defects(&g, x.data(), u.data(), tf, dm.data());
      *z = z0;
      for (int row = 0; row < rows; ++row) bad += !close(at(row, col), (dp[row] - dm[row]) / (2 * h));
    }
    INFO("N = " << n);
    CHECK(bad == 0);
  }
}

TEST_CASE("ocp cost (Eq. 3 by quadrature): gradient in the states and in t_f against central differences",
          "[ocp][model]") {
  Scene scene;
  const tg_ocp_weights wt{2.0, 2.0, 0.5};  // Table 5
  std::mt19937_64 rng(9);
  for (int n : {6, 30}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1;
    std::vector<double> x, u;
    wiggly(grid, x, u, rng);
    // One node inside the stationary obstacle (S < 1: the bounded extension of Eq. 7).
    const int inside = m / 2;
    x[NX * inside + TG_OCP_X] = 52;
    x[NX * inside + TG_OCP_Y] = 3;
    x[NX * inside + TG_OCP_Z] = 13;
    double tf = 12.0;
    std::vector<double> gx(NX * m);
    double g_tf = 0;
    const double j0 = tg_ocp_cost(&g, &wt, &scene.sc, x.data(), tf, gx.data(), &g_tf);
    CHECK(std::isfinite(j0));
    CHECK(j0 > 0);
    for (int col = 0; col <= NX * m; ++col) {
      double* z = col < NX * m ? &x[col] : &tf;
      const double z0 = *z, h = 1e-6 * (1 + std::fabs(z0));
      *z = z0 + h;
      const double jp = tg_ocp_cost(&g, &wt, &scene.sc, x.data(), tf, nullptr, nullptr);
      *z = z0 - h;
      const double jm = tg_ocp_cost(&g, &wt, &scene.sc, x.data(), tf, nullptr, nullptr);
      *z = z0;
      const double analytic = col < NX * m ? gx[col] : g_tf;
      INFO("N = " << n << ", variable " << col << ": " << analytic << " vs " << (jp - jm) / (2 * h));
      CHECK(std::fabs(analytic - (jp - jm) / (2 * h)) <= 1e-6 * (1 + std::fabs(j0)));
    }
  }
}

TEST_CASE("ocp node clearance: gradient in p and in t_f (moving obstacle) against central differences",
          "[ocp][model]") {
  Scene scene;
  const double p0[3] = {38, -9, 9};
  for (const tg_obstacle& obs : scene.obstacles) {
    for (double tau : {-1.0, -0.3, 0.7, 1.0}) {
      double p[3] = {p0[0], p0[1], p0[2]}, tf = 9.0, grad[3], d_tf;
      tg_ocp_node_clearance(&obs, p, tau, tf, grad, &d_tf);
      for (int c = 0; c <= 3; ++c) {
        double* z = c < 3 ? &p[c] : &tf;
        const double z0 = *z, h = 1e-6 * (1 + std::fabs(z0));
        *z = z0 + h;
        const double hp = tg_ocp_node_clearance(&obs, p, tau, tf, nullptr, nullptr);
        *z = z0 - h;
        const double hm = tg_ocp_node_clearance(&obs, p, tau, tf, nullptr, nullptr);
        *z = z0;
        CHECK(close(c < 3 ? grad[c] : d_tf, (hp - hm) / (2 * h)));
      }
      if (obs.velocity[0] == 0 || tau == -1.0) CHECK(d_tf == 0.0);  // t_0 = 0 does not move
    }
  }
}

TEST_CASE("ocp: straight level flight to the goal, no obstacles: defects and cost vanish", "[ocp][model]") {
  // The analytic solution of problem.md Sec. 4 for start (0, 0, 10), v0 = 8,
  // gamma0 = psi0 = 0, goal (100, 0, 10) on the reference line: x = v0 t,
  // U = 0, t_f = 100 / 8; the cost is 0, its least value.
  tg_scenario sc{};
  sc.reference[0] = 0;
  sc.reference[1] = 10;
  const tg_ocp_weights wt{2.0, 2.0, 0.5};
  for (int n : {2, 10, 30, 60}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1;
    const double v0 = 8.0, tf = 100.0 / v0;
    std::vector<double> x(NX * m, 0.0), u(NU * m, 0.0), defect(NX * m);
    for (int i = 0; i < m; ++i) {
      x[NX * i + TG_OCP_X] = v0 * tg_ocp_node_time(grid.nodes[i], tf);
      x[NX * i + TG_OCP_Z] = 10;
      x[NX * i + TG_OCP_V] = v0;
    }
    CHECK(x[TG_OCP_X] == 0.0);
    CHECK(x[NX * n + TG_OCP_X] == 100.0);
    tg_ocp_defects(&g, x.data(), u.data(), tf, defect.data());
    double worst = 0;
    for (double d : defect) worst = std::max(worst, std::fabs(d));
    INFO("N = " << n << ": worst defect " << worst);
    CHECK(worst <= 1e-12 * n * n);
    CHECK(tg_ocp_cost(&g, &wt, &sc, x.data(), tf, nullptr, nullptr) == 0.0);
  }
}

TEST_CASE("ocp: polynomial flights have no defect, a steady turn's shrink spectrally", "[ocp][model]") {
  for (int n : {4, 10, 30}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1;
    // A straight climb at constant path angle and constant acceleration:
    // v = v0 + a t, s = v0 t + a t^2 / 2 along (cos g, 0, sin g); degree 2 in tau.
    const double v0 = 8, a = 0.25, gam = 0.1, tf = 10;
    std::vector<double> x(NX * m, 0.0), u(NU * m, 0.0), defect(NX * m);
    for (int i = 0; i < m; ++i) {
      const double t = tg_ocp_node_time(grid.nodes[i], tf), s = v0 * t + 0.5 * a * t * t;
      x[NX * i + TG_OCP_X] = s * std::cos(gam);
      x[NX * i + TG_OCP_Z] = 10 + s * std::sin(gam);
      x[NX * i + TG_OCP_V] = v0 + a * t;
      x[NX * i + TG_OCP_GAMMA] = gam;
      u[NU * i + TG_OCP_A] = a;
    }
    tg_ocp_defects(&g, x.data(), u.data(), tf, defect.data());
    double worst = 0;
    for (double d : defect) worst = std::max(worst, std::fabs(d));
    INFO("climb, N = " << n << ": " << worst);
    CHECK(worst <= 1e-11 * n * n);
  }
  // A level turn at constant rate w: x = (v/w) sin(w t), y = (v/w)(1 - cos(w t)),
  // psi = w t: not a polynomial; the defects fall like the interpolation error.
  double previous = 0.0;
  for (int n : {6, 12, 24}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1;
    const double v = 9, w = 0.3, tf = 10;
    std::vector<double> x(NX * m, 0.0), u(NU * m, 0.0), defect(NX * m);
    for (int i = 0; i < m; ++i) {
      const double t = tg_ocp_node_time(grid.nodes[i], tf);
      x[NX * i + TG_OCP_X] = v / w * std::sin(w * t);
      x[NX * i + TG_OCP_Y] = v / w * (1 - std::cos(w * t));
      x[NX * i + TG_OCP_Z] = 10;
      x[NX * i + TG_OCP_V] = v;
      x[NX * i + TG_OCP_PSI] = w * t;
      u[NU * i + TG_OCP_WP] = w;
    }
    tg_ocp_defects(&g, x.data(), u.data(), tf, defect.data());
    double worst = 0;
    for (double d : defect) worst = std::max(worst, std::fabs(d));
    INFO("turn, N = " << n << ": " << worst);
    if (previous > 0) CHECK(worst < previous * 1e-3);  // doubling N gains far more than any power of h would
    previous = worst;
  }
  CHECK(previous < 1e-10);
}

TEST_CASE("ocp cost: LGL quadrature of Eq. 3 is exact for polynomial integrands of degree <= 2N - 1",
          "[ocp][model]") {
  // y = c t, z = z_d + e t^2 on nodes; no obstacles: J = beta c^2 tf^3 / 3 + eta e^2 tf^5 / 5.
  tg_scenario sc{};
  sc.reference[0] = 0;
  sc.reference[1] = 10;
  const tg_ocp_weights wt{2.0, 3.0, 0.5};
  const double c = 0.7, e = 0.05, tf = 9.0;
  for (int n : {3, 8, 30}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    std::vector<double> x(NX * (n + 1), 0.0);
    for (int i = 0; i <= n; ++i) {
      const double t = tg_ocp_node_time(grid.nodes[i], tf);
      x[NX * i + TG_OCP_Y] = c * t;
      x[NX * i + TG_OCP_Z] = 10 + e * t * t;
    }
    const double exact = wt.beta * c * c * std::pow(tf, 3) / 3 + wt.eta * e * e * std::pow(tf, 5) / 5;
    INFO("N = " << n);
    CHECK(tg_ocp_cost(&g, &wt, &sc, x.data(), tf, nullptr, nullptr) == Approx(exact).epsilon(1e-13));
  }
}

namespace {

// The runtime's parameters from the paper's OCP spec (vehicle, control
// bounds, eps_c: what the node rows read).
tg_params ocp_n30_params() {
  const trajgen::OcpSpec s = trajgen::load_ocp_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json");
  tg_params p{};
  p.mass = s.vehicle.mass;
  p.air_density = s.vehicle.air_density;
  p.wing_area = s.vehicle.wing_area;
  p.gravity = s.vehicle.gravity;
  p.cd0 = s.vehicle.cd0;
  p.cl_alpha = s.vehicle.cl_alpha;
  p.k_induced = s.vehicle.induced_drag_factor();
  p.alpha_max = s.control_bounds.alpha.hi;
  p.bank_max = s.control_bounds.bank.hi;
  p.thrust_max = s.control_bounds.thrust.hi;
  p.eps_c = s.turn_margin;
  return p;
}

}  // namespace

TEST_CASE("ocp node control rows: max(Table 4, exact thrust) and their Jacobians against central differences",
          "[ocp][model]") {
  const tg_params prm = ocp_n30_params();
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int exact_taken = 0, table4_taken = 0;
  for (int c = 0; c < 300; ++c) {
    double x[NX] = {50, 0, 10, 8 + 4 * unit(rng), -0.7 + 1.4 * unit(rng), 0.3};
    double u[NU] = {-3 + 6 * unit(rng), -1 + 2 * unit(rng), -0.5 + unit(rng)};
    double g[6], jx[6 * NX], ju[6 * NU];
    tg_ocp_node_control_rows(&prm, x, u, g, jx, ju);
    // Which variant is the larger, from tg_control_rows itself.
    tg_state_rows t4, ex;
    tg_control_rows(&prm, x[TG_OCP_V], x[TG_OCP_GAMMA], u[0], u[1], u[2], 0, &t4);
    tg_control_rows(&prm, x[TG_OCP_V], x[TG_OCP_GAMMA], u[0], u[1], u[2], 1, &ex);
    for (int r = 0; r < 6; ++r) {
      CHECK(g[r] == (r < 2 ? std::max(t4.g[r], ex.g[r]) : t4.g[r]));
      if (r < 2) (ex.g[r] > t4.g[r] ? exact_taken : table4_taken) += 1;
    }
    for (int j = 0; j < NX + NU; ++j) {
      double* z = j < NX ? &x[j] : &u[j - NX];
      const double z0 = *z, h = 1e-7 * (1 + std::fabs(z0));
      double gp[6], gm[6];
      *z = z0 + h;
      tg_ocp_node_control_rows(&prm, x, u, gp, nullptr, nullptr);
      *z = z0 - h;
      tg_ocp_node_control_rows(&prm, x, u, gm, nullptr, nullptr);
      *z = z0;
      for (int r = 0; r < 6; ++r) {
        if (r < 2 && std::fabs(ex.g[r] - t4.g[r]) < 1e-4) continue;  // at a kink of the max
        const double analytic = j < NX ? jx[NX * r + j] : ju[NU * r + (j - NX)];
        INFO("case " << c << " row " << r << " variable " << j);
        CHECK(close(analytic, (gp[r] - gm[r]) / (2 * h)));
      }
    }
  }
  CHECK(exact_taken > 50);  // both sides of the max were exercised
  CHECK(table4_taken > 50);
}

TEST_CASE("ocp node control rows: straight level flight is inside them, a hard pull-up is not", "[ocp][model]") {
  const tg_params prm = ocp_n30_params();
  for (double v : {8.0, 10.0, 12.0}) {
    const double x[NX] = {0, 0, 10, v, 0, 0}, u[NU] = {0, 0, 0};
    double g[6];
    tg_ocp_node_control_rows(&prm, x, u, g, nullptr, nullptr);
    for (int r = 0; r < 6; ++r) CHECK(g[r] < 0.0);
  }
  // omega_gamma above Table 4's hi = alpha_max cos(bank_max) rho v S C_La / (2M) - g/v.
  const double x[NX] = {0, 0, 10, 8, 0, 0}, u[NU] = {0, 2.0, 0};
  double g[6];
  tg_ocp_node_control_rows(&prm, x, u, g, nullptr, nullptr);
  CHECK(g[3] > 0.0);
  // A NaN or Inf in the speed, the angle or a control violates every row, never dropped.
  for (int k : {3, 4, 6, 7, 8}) {
    for (double bad : {std::nan(""), HUGE_VAL}) {
      double xb[NX] = {0, 0, 10, 8, 0, 0}, ub[NU] = {0, 0, 0};
      (k < NX ? xb[k] : ub[k - NX]) = bad;
      tg_ocp_node_control_rows(&prm, xb, ub, g, nullptr, nullptr);
      INFO("variable " << k << " = " << bad);
      for (int r = 0; r < 6; ++r) CHECK(g[r] >= 1e20);
    }
  }
}
