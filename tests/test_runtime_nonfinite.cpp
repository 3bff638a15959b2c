// Never a false "feasible" from a non-finite value (issue: an obstacle whose
// clearance overflows made the runtime claim a straight line through a wall).
// Each overflow path is tried twice: the measure the final check rests on
// (tg_evaluate) must count the NaN as violated without erasing the wall's
// violation, and tg_solve_with must refuse the scenario before solving.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_runtime_support.hpp"
extern "C" {
#include "tg_finite.h"
#include "tg_layout.h"
}

using namespace trajgen;

namespace {

tg_params paper_params() {
  tg_params p{};
  p.n_points = TG_N;
  p.mass = TG_MASS; p.air_density = TG_AIR_DENSITY; p.wing_area = TG_WING_AREA; p.gravity = TG_GRAVITY;
  p.cd0 = TG_CD0; p.cl_alpha = TG_CL_ALPHA; p.k_induced = TG_K_INDUCED;
  p.alpha_max = TG_ALPHA_MAX; p.bank_max = TG_BANK_MAX; p.thrust_max = TG_THRUST_MAX;
  p.lo[0] = TG_X_LO; p.hi[0] = TG_X_HI; p.lo[1] = TG_Y_LO; p.hi[1] = TG_Y_HI;
  p.lo[2] = TG_Z_LO; p.hi[2] = TG_Z_HI; p.lo[3] = TG_V_LO; p.hi[3] = TG_V_HI;
  p.gamma_lo = TG_GAMMA_LO; p.gamma_hi = TG_GAMMA_HI;
  p.kappa = TG_KAPPA; p.beta = TG_BETA; p.eta = TG_ETA; p.robustness = TG_ROBUSTNESS;
  p.eps_s = TG_EPS_S; p.eps_c = TG_EPS_C;
  return p;
}

tg_obstacle stationary(std::array<double, 3> c, std::array<double, 3> a, std::array<double, 3> p) {
  tg_obstacle o{};
  for (int k = 0; k < 3; ++k) {
    o.center[k] = c[k];
    o.semi_axes[k] = a[k];
    o.exponents[k] = p[k];
  }
  return o;
}

// A wall across the whole corridor at x = 50: the straight line start ->
// goal crosses it, so no straight line is feasible.
tg_obstacle wall() { return stationary({50, 0, 10}, {3, 200, 200}, {2, 10, 10}); }

// Obstacles whose clearance overflows at the line's points (all lie in
// the state bounds; the obstacles are far from the line or harmless, so only
// the arithmetic, not the geometry, can hide the wall).
struct Hostile {
  std::string what;
  tg_obstacle obstacle;
};
std::vector<Hostile> hostile_obstacles() {
  std::vector<Hostile> out;
  out.push_back({"semi-axis 1e-308", stationary({50, 30, 10}, {1e-308, 5, 5}, {2, 2, 2})});
  out.push_back({"centre at -1e308", stationary({-1e308, 0, 10}, {0.5, 5, 5}, {2, 2, 2})});
  tg_obstacle fast = stationary({200, 40, 10}, {5, 5, 5}, {2, 2, 2});
  fast.velocity[0] = 1e308;
  out.push_back({"speed 1e308", fast});
  out.push_back({"exponent 1e308", stationary({50, 30, 10}, {5, 5, 5}, {1e308, 2, 2})});
  out.push_back({"NaN centre", stationary({std::nan(""), 30, 10}, {5, 5, 5}, {2, 2, 2})});
  return out;
}

tg_scenario line_scenario(const std::vector<tg_obstacle>& obstacles) {
  tg_scenario sc{};
  const double start[6] = {0, 0, 10, 9, 0, 0};
  for (int k = 0; k < 6; ++k) sc.start[k] = start[k];
  sc.goal[0] = 100; sc.goal[1] = 0; sc.goal[2] = 10;
  sc.reference[0] = 0; sc.reference[1] = 10;
  sc.n_obstacles = static_cast<int>(obstacles.size());
  sc.obstacles = obstacles.data();
  return sc;
}

// The straight line of N + 2 points at 9 m/s, as the paper starts.
void straight_line(const tg_scenario& sc, std::vector<double>& pts, std::vector<double>& v) {
  const int nt = TG_N + 2;
  pts.assign(3 * nt, 0.0);
  v.assign(nt, 9.0);
  for (int i = 0; i < nt; ++i)
    for (int c = 0; c < 3; ++c)
      pts[3 * i + c] = sc.start[c] + (sc.goal[c] - sc.start[c]) * i / (TG_N + 1.0);
}

tg_evaluation evaluate(const tg_scenario& sc) {
  const tg_params prm = paper_params();
  std::vector<double> pts, v, t(TG_N + 2);
  straight_line(sc, pts, v);
  tg_evaluation e{};
  tg_evaluate(&prm, &sc, pts.data(), v.data(), t.data(), nullptr, &e);
  return e;
}

}  // namespace

TEST_CASE("finiteness is read from the bits and no violation helper drops a NaN", "[runtime]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(tg_is_finite(0.0));
  CHECK(tg_is_finite(-1e308));
  CHECK(tg_is_finite(std::numeric_limits<double>::denorm_min()));
  CHECK_FALSE(tg_is_finite(nan));
  CHECK_FALSE(tg_is_finite(inf));
  CHECK_FALSE(tg_is_finite(-inf));
  CHECK(tg_is_nan(nan));
  CHECK(tg_is_nan(-nan));
  CHECK_FALSE(tg_is_nan(inf));
  CHECK_FALSE(tg_is_nan(1.0));
  // in both argument orders, and after a later comparison
  CHECK(tg_worse(0.0, nan) == TG_NONFINITE_VIOLATION);
  CHECK(tg_worse(nan, 0.0) == TG_NONFINITE_VIOLATION);
  CHECK(tg_worse(tg_worse(1.0, nan), 2.0) == TG_NONFINITE_VIOLATION);
  CHECK(tg_worse(-inf, 0.5) == TG_NONFINITE_VIOLATION);
  CHECK(tg_worse(0.25, 0.5) == 0.5);
}

TEST_CASE("the wall alone is seen as violated by the measure of the final check", "[runtime]") {
  const std::vector<tg_obstacle> obstacles{wall()};
  const tg_evaluation e = evaluate(line_scenario(obstacles));
  CHECK(e.worst > 1.0);
  CHECK(std::isfinite(e.cost));
}

TEST_CASE("an overflowing clearance never erases another obstacle's violation", "[runtime]") {
  for (const Hostile& hostile : hostile_obstacles()) {
    for (const bool hostile_first : {false, true}) {
      INFO(hostile.what << (hostile_first ? ", listed before the wall" : ", listed after the wall"));
      std::vector<tg_obstacle> obstacles{wall()};
      obstacles.insert(hostile_first ? obstacles.begin() : obstacles.end(), hostile.obstacle);
      const tg_evaluation e = evaluate(line_scenario(obstacles));
      // A non-finite value is the largest violation there is, never none.
      CHECK(e.worst >= TG_NONFINITE_VIOLATION);
      CHECK(e.l1 >= TG_NONFINITE_VIOLATION);
      CHECK(std::isfinite(e.worst));
    }
  }
}

TEST_CASE("a point deep inside a p = 10 obstacle is violated and every measure finite", "[runtime]") {
  // The line runs through the centre of a high-exponent obstacle: S ~ 1e-90
  // at the centre point, exp(1/S) overflows, the robustness term must not.
  const std::vector<tg_obstacle> obstacles{stationary({50, 0, 10}, {10, 10, 10}, {10, 10, 10})};
  const tg_evaluation e = evaluate(line_scenario(obstacles));
  CHECK(e.worst > 1.0);
  CHECK(e.worst < TG_NONFINITE_VIOLATION);
  CHECK(std::isfinite(e.cost));
  CHECK(std::isfinite(e.l1));
}

TEST_CASE("a non-finite point is never within tolerance", "[runtime]") {
  const std::vector<tg_obstacle> none;
  const tg_scenario sc = line_scenario(none);
  const tg_params prm = paper_params();
  std::vector<double> pts, v, t(TG_N + 2);
  for (const double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    for (const int coordinate : {0, 1, 2, 3}) {
      straight_line(sc, pts, v);
      if (coordinate < 3) pts[3 * 7 + coordinate] = bad; else v[7] = bad;
      tg_evaluation e{};
      tg_evaluate(&prm, &sc, pts.data(), v.data(), t.data(), nullptr, &e);
      INFO("coordinate " << coordinate << " = " << bad);
      CHECK_FALSE(e.worst <= 1e-6);
      CHECK(e.worst >= TG_NONFINITE_VIOLATION);
    }
  }
}

TEST_CASE("tg_solve_with refuses every overflow scenario instead of claiming the wall clear", "[runtime]") {
  std::vector<unsigned char> ws(tg_workspace_size() + sizeof(double));
  void* aligned = ws.data() + (sizeof(double) - reinterpret_cast<std::uintptr_t>(ws.data()) % sizeof(double)) %
                                  sizeof(double);
  for (const Hostile& hostile : hostile_obstacles()) {
    INFO(hostile.what);
    const std::vector<tg_obstacle> obstacles{wall(), hostile.obstacle};
    const tg_scenario sc = line_scenario(obstacles);
    std::vector<tg_point> pts(static_cast<std::size_t>(TG_N + 2));
    tg_solve_info info{};
    CHECK(tg_check_input(&sc, nullptr) == TG_STATUS_BAD_INPUT);
    const int status = tg_solve_with(aligned, tg_workspace_size(), nullptr, &sc, pts.data(), &info, nullptr, nullptr);
    CHECK(status == TG_STATUS_BAD_INPUT);
    CHECK(info.status == TG_STATUS_BAD_INPUT);
  }
}

TEST_CASE("a solve through the wall alone is not claimed feasible unless it goes round", "[runtime]") {
  // The honest outcome of the wall: it spans the corridor within the state
  // bounds, so no trajectory clears it; the runtime must say so.
  std::vector<unsigned char> ws(tg_workspace_size() + sizeof(double));
  void* aligned = ws.data() + (sizeof(double) - reinterpret_cast<std::uintptr_t>(ws.data()) % sizeof(double)) %
                                  sizeof(double);
  const std::vector<tg_obstacle> obstacles{wall()};
  const tg_scenario sc = line_scenario(obstacles);
  std::vector<tg_point> pts(static_cast<std::size_t>(TG_N + 2));
  tg_solve_info info{};
  const int status = tg_solve_with(aligned, tg_workspace_size(), nullptr, &sc, pts.data(), &info, nullptr, nullptr);
  CHECK(status != TG_STATUS_FEASIBLE);
  CHECK_FALSE(info.max_violation <= 1e-6);
}
