// The OCP's SCP subproblem as runtime/ocp/tg_ocp_scp.c writes it into the
// emitted ocp_n30 QP (generated/ocp_n30): every row of A and G and the
// cost's gradient against central differences of tg_ocp_model.h at a
// generic point (and the pattern complete: no derivative outside it), the
// right-hand sides reproduce the functions at the point, and the emitted
// solver solves the subproblem at the cold start, its answer within the
// rows and the box.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

extern "C" {
#include "tg_ocp_scp.h"
#include "tg_ocp_start.h"
#include "tg_runtime.h"
}

namespace {

constexpr int kNodes = TG_OCP_NODES, kPrimary = TG_OCP_N_PRIMARY;

struct Scenario {
  tg_scenario sc{};
  tg_obstacle obstacles[4]{};
};

// problems/scenarios/example.json.
void example(Scenario& s) {
  const double centers[4][3] = {{25, 3, 10}, {72, -6, 10}, {50, -24, 10}, {80, 15, 10}};
  const double axes[4][3] = {{6, 6, 8}, {6, 8, 10}, {5, 5, 5}, {5, 5, 5}};
  const double exps[4][3] = {{2, 2, 2}, {4, 4, 2}, {2, 2, 2}, {2, 2, 2}};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      s.obstacles[i].center[k] = centers[i][k];
      s.obstacles[i].semi_axes[k] = axes[i][k];
      s.obstacles[i].exponents[k] = exps[i][k];
    }
  tg_obstacle_velocity(4.0, 1.5707963267948966, 0.0, s.obstacles[2].velocity);
  tg_obstacle_velocity(2.0, -1.5707963267948966, 0.0, s.obstacles[3].velocity);
  s.sc.start[2] = 10;
  s.sc.start[3] = 8;
  s.sc.goal[0] = 100;
  s.sc.goal[2] = 10;
  s.sc.reference[1] = 10;
  s.sc.n_obstacles = 4;
  s.sc.obstacles = s.obstacles;
}

struct Point {
  std::vector<double> x = std::vector<double>(TG_OCP_NX * kNodes), u = std::vector<double>(TG_OCP_NU * kNodes);
  double tf = 0;
  std::vector<double> w() const {  // the QP's primary unknowns
    std::vector<double> w(kPrimary);
    for (int i = 0; i < kNodes; ++i) {
      for (int k = 0; k < TG_OCP_NX; ++k) w[TG_OCP_VAR_NODE(i, k)] = x[TG_OCP_NX * i + k];
      for (int k = 0; k < TG_OCP_NU; ++k) w[TG_OCP_VAR_NODE(i, TG_OCP_NX + k)] = u[TG_OCP_NU * i + k];
    }
    w[TG_OCP_VAR_TF] = tf;
    return w;
  }
  static Point of(const std::vector<double>& w) {
    Point p;
    tg_ocp_unpack(w.data(), p.x.data(), p.u.data(), &p.tf);
    return p;
  }
};

// Column c of a CSC matrix of the emitted pattern as a dense vector.
template <typename Ptr, typename Ind>
std::vector<double> column(const Ptr* colptr, const Ind* rowind, const double* values, int rows, int c) {
  std::vector<double> col(rows, 0.0);
  for (int t = colptr[c]; t < colptr[c + 1]; ++t) col[rowind[t]] = values[t];
  return col;
}

// Every row function the QP linearises, at w: the defects (A's first rows),
// and the G rows of clearance (level - h) and control (g), in their order.
void rows_at(const tg_ocp_subproblem& sp, const tg_scenario& sc, const std::vector<int>& slots,
             const std::vector<double>& w, std::vector<double>& defects, std::vector<double>& g_rows) {
  const Point p = Point::of(w);
  defects.assign(TG_OCP_NX * kNodes, 0.0);
  tg_ocp_defects(&tg_ocp_lgl_grid, p.x.data(), p.u.data(), p.tf, defects.data());
  g_rows.assign(TG_OCP_ROW_SLACK, 0.0);
  for (int i = 1; i < kNodes; ++i)
    for (int k = 0; k < TG_OCP_SLOTS; ++k) {
      const int slot = (i - 1) * TG_OCP_SLOTS + k;
      if (slots[slot] < 0) continue;
      const tg_obstacle* obs = &sc.obstacles[slots[slot]];
      g_rows[TG_OCP_ROW_CLEARANCE + slot] =
          tg_clearance_level(&sp.prm, obs) -
          tg_ocp_node_clearance(obs, &p.x[TG_OCP_NX * i], tg_ocp_lgl_grid.tau[i], p.tf, nullptr, nullptr);
    }
  for (int i = 0; i < kNodes; ++i)
    tg_ocp_node_control_rows(&sp.prm, &p.x[TG_OCP_NX * i], &p.u[TG_OCP_NU * i],
                             &g_rows[TG_OCP_ROW_CONTROL + TG_OCP_CONTROL_ROWS * i], nullptr, nullptr);
}

double cost_at(const tg_ocp_subproblem& sp, const tg_scenario& sc, const std::vector<double>& w) {
  const Point p = Point::of(w);
  return tg_ocp_cost(&tg_ocp_lgl_grid, &sp.weights, &sc, p.x.data(), p.tf, nullptr, nullptr);
}

}  // namespace

TEST_CASE("the OCP subproblem's rows and cost are tg_ocp_model's linearisation (central differences)", "[ocp]") {
  Scenario s;
  example(s);
  tg_ocp_subproblem sp;
  tg_ocp_default_subproblem(&sp);
  Point p0;
  REQUIRE(tg_ocp_cold_start(&tg_ocp_lgl_grid, &s.sc, TG_OCP_FINAL_TIME_LO, TG_OCP_FINAL_TIME_HI, p0.x.data(),
                            p0.u.data(), &p0.tf) == 0);
  // A generic point: every derivative of Eq. 8 and the rows nonzero.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < kNodes; ++i) {
    const double scale[6] = {1.0, 2.0, 1.0, 0.8, 0.15, 0.3};
    for (int k = 0; k < TG_OCP_NX; ++k) p0.x[TG_OCP_NX * i + k] += scale[k] * unit(rng);
    for (int k = 0; k < TG_OCP_NU; ++k) p0.u[TG_OCP_NU * i + k] = 0.3 * unit(rng);
  }
  p0.tf += 0.4;
  std::vector<int> slots(TG_OCP_N * TG_OCP_SLOTS);
  tg_ocp_assign_slots(&sp, &s.sc, p0.x.data(), p0.tf, slots.data());
  CHECK(std::count(slots.begin(), slots.end(), -1) == 0);  // 4 obstacles, 4 slots
  auto qp = std::make_unique<tg_qp_data>();
  REQUIRE(tg_ocp_fill_qp(&sp, &s.sc, slots.data(), p0.x.data(), p0.u.data(), p0.tf, qp.get()) == 0);

  const std::vector<double> w0 = p0.w();
  std::vector<double> d0, g0;
  rows_at(sp, s.sc, slots, w0, d0, g0);
  // At the point the linear rows are the functions: A w0 - b = defect, G w0 - h = g (nu, slacks 0).
  std::vector<double> aw(TG_OCP_NEQ, 0.0), gw(TG_OCP_NROW, 0.0);
  for (int c = 0; c < kPrimary; ++c) {
    for (int t = tg_qp_A_colptr[c]; t < tg_qp_A_colptr[c + 1]; ++t) aw[tg_qp_A_rowind[t]] += qp->A[t] * w0[c];
    for (int t = tg_qp_G_colptr[c]; t < tg_qp_G_colptr[c + 1]; ++t) gw[tg_qp_G_rowind[t]] += qp->G[t] * w0[c];
  }
  double worst_value = 0;
  for (int r = 0; r < TG_OCP_NX * kNodes; ++r) worst_value = std::max(worst_value, std::abs(aw[r] - qp->b[r] - d0[r]));
  for (int r = 0; r < TG_OCP_ROW_SLACK; ++r)
    worst_value = std::max(worst_value, std::abs(gw[r] - qp->h[r] - g0[r]) / (1 + std::abs(g0[r])));
  CHECK(worst_value < 1e-9);
  for (int k = 0; k < 6; ++k) CHECK(qp->b[TG_OCP_ROW_START + k] == s.sc.start[k]);
  for (int k = 0; k < 3; ++k) CHECK(qp->b[TG_OCP_ROW_GOAL + k] == s.sc.goal[k]);

  // Every primary column of A (defect rows) and G (clearance, control rows)
  // against central differences; entries outside the pattern must vanish.
  double worst_a = 0, worst_g = 0, worst_q = 0;
  int compared = 0;
  std::vector<double> dp, dm, gp, gm;
  for (int c = 0; c < kPrimary; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(w0[c]));
    std::vector<double> wp = w0, wm = w0;
    wp[c] += h;
    wm[c] -= h;
    rows_at(sp, s.sc, slots, wp, dp, gp);
    rows_at(sp, s.sc, slots, wm, dm, gm);
    const std::vector<double> a = column(tg_qp_A_colptr, tg_qp_A_rowind, qp->A, TG_OCP_NEQ, c);
    const std::vector<double> g = column(tg_qp_G_colptr, tg_qp_G_rowind, qp->G, TG_OCP_NROW, c);
    for (int r = 0; r < TG_OCP_NX * kNodes; ++r) {
      const double fd = (dp[r] - dm[r]) / (2 * h);
      worst_a = std::max(worst_a, std::abs(fd - a[r]) / (1 + std::abs(a[r])));
      ++compared;
    }
    for (int r = 0; r < TG_OCP_ROW_SLACK; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      worst_g = std::max(worst_g, std::abs(fd - g[r]) / (1 + std::abs(g[r])));
      ++compared;
    }
    // the cost's gradient: P w0 + q on the primaries (P symmetric, stored as
    // its upper triangle: the robustness term's position blocks couple x, y, z)
    double pw0 = 0.0;
    for (int cc = 0; cc < TG_QP_N; ++cc)
      for (int t = tg_qp_P_colptr[cc]; t < tg_qp_P_colptr[cc + 1]; ++t) {
        const int rr = tg_qp_P_rowind[t];
        if (cc == c) pw0 += qp->P[t] * w0[rr];
        else if (rr == c) pw0 += qp->P[t] * w0[cc];
      }
    const double model_grad = qp->q[c] + pw0;
    const double fd_cost = (cost_at(sp, s.sc, wp) - cost_at(sp, s.sc, wm)) / (2 * h);
    worst_q = std::max(worst_q, std::abs(fd_cost - model_grad) / (1 + std::abs(fd_cost)));
  }
  INFO(compared << " entries compared");
  CHECK(worst_a < 1e-6);
  CHECK(worst_g < 1e-5);
  CHECK(worst_q < 1e-5);
  // The elastic part: nu+ and nu- enter defect row r with +1 and -1, penalised.
  for (int r = 0; r < TG_OCP_NX * kNodes; ++r) {
    CHECK(column(tg_qp_A_colptr, tg_qp_A_rowind, qp->A, TG_OCP_NEQ, TG_OCP_VAR_NU_PLUS + r)[r] == 1.0);
    CHECK(column(tg_qp_A_colptr, tg_qp_A_rowind, qp->A, TG_OCP_NEQ, TG_OCP_VAR_NU_MINUS + r)[r] == -1.0);
    CHECK(qp->q[TG_OCP_VAR_NU_PLUS + r] == sp.penalty);
  }
}

TEST_CASE("the emitted solver solves the OCP subproblem at the cold start", "[ocp]") {
  Scenario s;
  example(s);
  tg_ocp_subproblem sp;
  tg_ocp_default_subproblem(&sp);
  Point p0;
  REQUIRE(tg_ocp_cold_start(&tg_ocp_lgl_grid, &s.sc, TG_OCP_FINAL_TIME_LO, TG_OCP_FINAL_TIME_HI, p0.x.data(),
                            p0.u.data(), &p0.tf) == 0);
  std::vector<int> slots(TG_OCP_N * TG_OCP_SLOTS);
  tg_ocp_assign_slots(&sp, &s.sc, p0.x.data(), p0.tf, slots.data());
  auto qp = std::make_unique<tg_qp_data>();
  REQUIRE(tg_ocp_fill_qp(&sp, &s.sc, slots.data(), p0.x.data(), p0.u.data(), p0.tf, qp.get()) == 0);
  auto work = std::make_unique<tg_qp_workspace>();
  tg_qp_settings settings;
  tg_qp_default_settings(&settings);
  tg_qp_info info;
  const int status = tg_qp_solve(work.get(), qp.get(), &settings, &info);
  INFO("status " << status << ", " << info.iterations << " iterations, objective " << info.objective);
  REQUIRE(status == TG_QP_SOLVED);
  // The answer within the rows (independently of the solver's residuals)
  // and the box; the start and goal hold.
  const double* w = work->x;
  std::vector<double> aw(TG_OCP_NEQ, 0.0), gw(TG_OCP_NROW, 0.0);
  for (int c = 0; c < TG_OCP_NVAR; ++c) {
    for (int t = tg_qp_A_colptr[c]; t < tg_qp_A_colptr[c + 1]; ++t) aw[tg_qp_A_rowind[t]] += qp->A[t] * w[c];
    for (int t = tg_qp_G_colptr[c]; t < tg_qp_G_colptr[c + 1]; ++t) gw[tg_qp_G_rowind[t]] += qp->G[t] * w[c];
  }
  double eq = 0, ineq = 0;
  for (int r = 0; r < TG_OCP_NEQ; ++r) eq = std::max(eq, std::abs(aw[r] - qp->b[r]));
  for (int r = 0; r < TG_OCP_NROW; ++r) ineq = std::max(ineq, gw[r] - qp->h[r]);
  CHECK(eq < 1e-6);
  CHECK(ineq < 1e-6);
  for (int k = 0; k < 6; ++k) CHECK(w[TG_OCP_VAR_NODE(0, k)] == Approx(s.sc.start[k]).margin(1e-6));
  for (int k = 0; k < 3; ++k) CHECK(w[TG_OCP_VAR_NODE(TG_OCP_N, k)] == Approx(s.sc.goal[k]).margin(1e-6));
  CHECK(w[TG_OCP_VAR_TF] >= TG_OCP_FINAL_TIME_LO - 1e-9);
  for (int e = 0; e < kPrimary; ++e) CHECK(std::abs(w[e] - p0.w()[e]) <= sp.trust_radius + 1e-6);
  // The straight line crosses obstacle 0: the step moves the nodes near it
  // off the line (its clearance rows are what bends it).
  double off_line = 0;
  for (int i = 0; i < kNodes; ++i) off_line = std::max(off_line, std::abs(w[TG_OCP_VAR_NODE(i, TG_OCP_Y)]));
  CHECK(off_line > 0.1);
}
