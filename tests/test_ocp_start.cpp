// Starting points of the OCP (runtime/tg_ocp_start.h): the cold start is
// the straight line with no defect; the warm start carries a trajectory's
// points onto the LGL nodes by PCHIP, exactly for straight flight, closely
// for a climb, continuously through a heading of +-pi.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ocp/lgl.hpp"
#include "tg_ocp_start.h"
#include "tg_pchip.h"

using trajgen::ocp::LglGrid;
using trajgen::ocp::lgl_grid;

namespace {

constexpr int NX = TG_OCP_NX, NU = TG_OCP_NU;

tg_lgl_grid view(const LglGrid& g) { return {g.n, g.nodes.data(), g.weights.data(), g.d.data()}; }

tg_scenario paper_scenario() {
  tg_scenario sc{};
  const double start[6] = {0, 0, 10, 8, 0, 0};
  std::copy(start, start + 6, sc.start);
  sc.goal[0] = 100;
  sc.goal[1] = 0;
  sc.goal[2] = 10;
  sc.reference[0] = 0;
  sc.reference[1] = 10;
  return sc;
}

double worst_defect(const tg_lgl_grid& g, const std::vector<double>& x, const std::vector<double>& u, double tf,
                    int state = -1) {
  std::vector<double> defect(x.size());
  tg_ocp_defects(&g, x.data(), u.data(), tf, defect.data());
  double worst = 0;
  for (std::size_t r = 0; r < defect.size(); ++r)
    if (state < 0 || static_cast<int>(r % NX) == state) worst = std::max(worst, std::fabs(defect[r]));
  return worst;
}

// Points of a flight given by a function of time, at the times ts.
template <class Flight>
std::vector<tg_point> sample(const std::vector<double>& ts, Flight flight) {
  std::vector<tg_point> pts;
  for (double t : ts) pts.push_back(flight(t));
  return pts;
}

}  // namespace

TEST_CASE("ocp cold start: the paper's straight line, start and goal exact, no defect", "[ocp][start]") {
  const tg_scenario sc = paper_scenario();
  for (int n : {4, 30}) {
    const LglGrid grid = lgl_grid(n);
    const tg_lgl_grid g = view(grid);
    const int m = n + 1;
    std::vector<double> x(NX * m, -1), u(NU * m, -1);
    double tf = -1;
    REQUIRE(tg_ocp_cold_start(&g, &sc, 1, 60, x.data(), u.data(), &tf) == 0);
    CHECK(tf == 12.5);
    for (int k = 0; k < NX; ++k) CHECK(x[k] == sc.start[k]);
    for (int k = 0; k < 3; ++k) CHECK(x[NX * n + k] == sc.goal[k]);
    for (double c : u) CHECK(c == 0.0);
    INFO("N = " << n);
    CHECK(worst_defect(g, x, u, tf) <= 1e-12);
    const tg_ocp_weights wt{2, 2, 0.5};
    CHECK(tg_ocp_cost(&g, &wt, &sc, x.data(), tf, nullptr, nullptr) == 0.0);
  }
}

TEST_CASE("ocp cold start: t_f clipped to its bounds; a climbing, turning line; bad input", "[ocp][start]") {
  const LglGrid grid = lgl_grid(10);
  const tg_lgl_grid g = view(grid);
  std::vector<double> x(NX * 11), u(NU * 11);
  double tf = 0;
  tg_scenario sc = paper_scenario();
  REQUIRE(tg_ocp_cold_start(&g, &sc, 1, 10, x.data(), u.data(), &tf) == 0);
  CHECK(tf == 10.0);
  CHECK(x[NX * 5 + TG_OCP_V] == 10.0);  // the speed follows t_f
  CHECK(x[TG_OCP_V] == 8.0);            // node 0 keeps the start state
  // Start aligned with a climbing, turning line: no defect at any node.
  sc.goal[1] = 30;
  sc.goal[2] = 25;
  const double dx = 100, dy = 30, dz = 15;
  sc.start[4] = std::atan2(dz, std::hypot(dx, dy));
  sc.start[5] = std::atan2(dy, dx);
  REQUIRE(tg_ocp_cold_start(&g, &sc, 1, 60, x.data(), u.data(), &tf) == 0);
  CHECK(tf == Approx(std::sqrt(dx * dx + dy * dy + dz * dz) / 8).epsilon(1e-15));
  CHECK(worst_defect(g, x, u, tf) <= 1e-10);
  // Refused: goal at the start, a NaN, t_f bounds upside down.
  tg_scenario same = paper_scenario();
  same.goal[0] = 0;
  same.goal[2] = 10;
  CHECK(tg_ocp_cold_start(&g, &same, 1, 60, x.data(), u.data(), &tf) == 1);
  tg_scenario nan = paper_scenario();
  nan.goal[1] = std::nan("");
  CHECK(tg_ocp_cold_start(&g, &nan, 1, 60, x.data(), u.data(), &tf) == 1);
  CHECK(tg_ocp_cold_start(&g, &sc, 5, 2, x.data(), u.data(), &tf) == 1);
  CHECK(tg_ocp_cold_start(&g, &sc, 0, 60, x.data(), u.data(), &tf) == 1);
}

TEST_CASE("ocp warm start: straight flight at constant speed is carried over exactly", "[ocp][start]") {
  // 32 points (start, 30 intermediate, goal) at uneven times, as a geometric answer has them.
  std::vector<double> ts;
  for (int k = 0; k < 32; ++k) ts.push_back(12.5 * (k + 0.3 * std::sin(k)) / 31);
  ts.front() = 0;
  ts.back() = 12.5;
  const auto pts = sample(ts, [](double t) { return tg_point{t, 8 * t, 0, 10, 8, 0, 0, 0, 0, 0, 0, 0, 0}; });
  const LglGrid grid = lgl_grid(30);
  const tg_lgl_grid g = view(grid);
  std::vector<double> x(NX * 31), u(NU * 31), scratch(TG_OCP_WARM_SCRATCH_DOUBLES(32));
  double tf = 0;
  for (int mode : {TG_OCP_WARM_CONTROLS_KNOTS, TG_OCP_WARM_CONTROLS_SLOPES}) {
    REQUIRE(tg_ocp_warm_start(&g, pts.data(), 32, mode, scratch.data(), x.data(), u.data(), &tf) == TG_PCHIP_OK);
    CHECK(tf == 12.5);
    for (int i = 0; i <= 30; ++i)
      CHECK(x[NX * i + TG_OCP_X] == Approx(8 * tg_ocp_node_time(grid.nodes[i], tf)).margin(1e-12));
    CHECK(x[NX * 30 + TG_OCP_X] == 100.0);
    for (double c : u) CHECK(c == Approx(0.0).margin(1e-13));
    CHECK(worst_defect(g, x, u, tf) <= 1e-11);
  }
}

TEST_CASE("ocp warm start: a climb at constant acceleration, both ways of taking the controls", "[ocp][start]") {
  const double v0 = 8, acc = 0.3, gam = 0.15;
  auto climb = [&](double t) {
    const double s = v0 * t + 0.5 * acc * t * t;
    return tg_point{t, s * std::cos(gam), 0, 10 + s * std::sin(gam), v0 + acc * t, gam, 0, acc, 0, 0, 0, 0, 0};
  };
  std::vector<double> ts;
  for (int k = 0; k < 32; ++k) ts.push_back(10.0 * k / 31);
  const auto pts = sample(ts, climb);
  const LglGrid grid = lgl_grid(30);
  const tg_lgl_grid g = view(grid);
  std::vector<double> x(NX * 31), u(NU * 31), scratch(TG_OCP_WARM_SCRATCH_DOUBLES(32));
  double tf = 0;
  double defect_v[2];
  for (int mode : {TG_OCP_WARM_CONTROLS_KNOTS, TG_OCP_WARM_CONTROLS_SLOPES}) {
    REQUIRE(tg_ocp_warm_start(&g, pts.data(), 32, mode, scratch.data(), x.data(), u.data(), &tf) == TG_PCHIP_OK);
    CHECK(tf == 10.0);
    const double first[NX] = {pts[0].x, pts[0].y, pts[0].z, pts[0].v, pts[0].gamma, pts[0].psi};
    for (int k = 0; k < NX; ++k) CHECK(x[k] == first[k]);  // node 0: the start, exactly
    for (int i = 0; i <= 30; ++i) {
      const tg_point exact = climb(tg_ocp_node_time(grid.nodes[i], tf));
      INFO("mode " << mode << ", node " << i);
      CHECK(x[NX * i + TG_OCP_X] == Approx(exact.x).margin(2e-3));
      CHECK(x[NX * i + TG_OCP_Z] == Approx(exact.z).margin(2e-3));
      CHECK(x[NX * i + TG_OCP_V] == Approx(exact.v).margin(1e-3));
      CHECK(u[NU * i + TG_OCP_A] == Approx(acc).margin(1e-9));  // v is linear: its PCHIP and slope are exact
    }
    defect_v[mode] = worst_defect(g, x, u, tf, TG_OCP_V);
    CHECK(worst_defect(g, x, u, tf) < 0.05);  // a start close to the solution, not the solution
  }
  INFO("v defects: knots " << defect_v[0] << ", slopes " << defect_v[1]);
  CHECK(defect_v[1] < defect_v[0] + 1e-12);  // the slopes are consistent with the interpolated v
}

TEST_CASE("ocp warm start: a heading through +-pi is unwrapped, not interpolated across the jump", "[ocp][start]") {
  // Heading from 2.9 rad increasing through pi; the points store it wrapped to (-pi, pi].
  std::vector<tg_point> pts;
  for (int k = 0; k < 12; ++k) {
    const double psi = 2.9 + 0.05 * k;
    pts.push_back({1.0 * k, 0, 0, 10, 8, 0, std::remainder(psi, 2 * M_PI), 0, 0, 0.05, 0, 0, 0});
  }
  const LglGrid grid = lgl_grid(16);
  const tg_lgl_grid g = view(grid);
  std::vector<double> x(NX * 17), u(NU * 17), scratch(TG_OCP_WARM_SCRATCH_DOUBLES(12));
  double tf = 0;
  REQUIRE(tg_ocp_warm_start(&g, pts.data(), 12, TG_OCP_WARM_CONTROLS_SLOPES, scratch.data(), x.data(), u.data(),
                            &tf) == TG_PCHIP_OK);
  for (int i = 0; i <= 16; ++i) {
    const double expected = 2.9 + 0.05 * tg_ocp_node_time(grid.nodes[i], tf);
    INFO("node " << i);
    CHECK(x[NX * i + TG_OCP_PSI] == Approx(expected).margin(1e-12));
    CHECK(u[NU * i + TG_OCP_WP] == Approx(0.05).margin(1e-12));
  }
  CHECK(x[NX * 16 + TG_OCP_PSI] > M_PI);  // continuous past pi
}

TEST_CASE("ocp warm start: refuses too few points, times not increasing, non-finite values", "[ocp][start]") {
  const LglGrid grid = lgl_grid(6);
  const tg_lgl_grid g = view(grid);
  std::vector<double> x(NX * 7), u(NU * 7), scratch(TG_OCP_WARM_SCRATCH_DOUBLES(4));
  double tf = 0;
  std::vector<tg_point> pts;
  for (int k = 0; k < 4; ++k) pts.push_back({1.0 * k, 8.0 * k, 0, 10, 8, 0, 0, 0, 0, 0, 0, 0, 0});
  CHECK(tg_ocp_warm_start(&g, pts.data(), 1, 0, scratch.data(), x.data(), u.data(), &tf) == TG_PCHIP_TOO_FEW);
  CHECK(tg_ocp_warm_start(&g, pts.data(), 4, 7, scratch.data(), x.data(), u.data(), &tf) == TG_PCHIP_TOO_FEW);
  auto same_time = pts;
  same_time[2].t = same_time[1].t;
  CHECK(tg_ocp_warm_start(&g, same_time.data(), 4, 0, scratch.data(), x.data(), u.data(), &tf) ==
        TG_PCHIP_NOT_INCREASING);
  auto nan = pts;
  nan[3].omega_gamma = std::nan("");
  CHECK(tg_ocp_warm_start(&g, nan.data(), 4, TG_OCP_WARM_CONTROLS_KNOTS, scratch.data(), x.data(), u.data(), &tf) ==
        TG_PCHIP_NONFINITE);
  // With the controls from the slopes, the points' own controls are not read.
  CHECK(tg_ocp_warm_start(&g, nan.data(), 4, TG_OCP_WARM_CONTROLS_SLOPES, scratch.data(), x.data(), u.data(), &tf) ==
        TG_PCHIP_OK);
}
