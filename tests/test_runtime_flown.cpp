// The runtime's flown-path check and repair (runtime/tg_flown_path.h,
// docs/scp_subproblem.md "The flown path"): the C integration against the
// host verifier's RK45 on real answers, and the repair of the one Monte Carlo
// answer of seeds 1..100 whose flown path entered a body (seed 19).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "test_runtime_support.hpp"
#include "verify/flight_model.hpp"
#include "verify/rk45.hpp"
extern "C" {
#include "tg_flown_path.h"
#include "tg_recover.h"
}

using namespace trajgen;

namespace {

struct Solved {
  Scenario scenario;
  CScenario c;
  std::vector<tg_point> points;
  tg_solve_info info{};
  int status = -1;
};

Solved solve_seed(unsigned long long seed) {
  static std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  const Spec spec = rt_test::default_spec();
  Solved s;
  s.scenario = random_scenario_valid(seed, spec);
  s.c = rt_test::to_c(s.scenario);
  s.points.resize(static_cast<size_t>(tg_points() + 2));
  tg_scp_settings set;
  tg_default_settings(&set);
  set.max_iterations = spec.scp.max_iterations;
  s.status = tg_solve_with(ws.data(), ws.size() * sizeof(double), &set, &s.c.sc, s.points.data(), &s.info,
                           nullptr, nullptr);
  return s;
}

// The C flown path of a solved answer: its own summary and per-obstacle minima.
tg_flown_summary fly(const Solved& s, double screen, std::vector<double>& per_obstacle) {
  tg_vehicle veh;
  tg_spec_vehicle(&veh);
  std::vector<double> scratch(TG_FLOWN_SCRATCH_DOUBLES);
  per_obstacle.assign(s.c.obstacles.size() + 1, 0.0);
  tg_flown_summary out{};
  tg_flown_path(&veh, s.c.sc.start, s.points.data(), static_cast<int>(s.points.size()), s.c.sc.obstacles,
                s.c.sc.n_obstacles, screen, per_obstacle.data(), scratch.data(), &out);
  return out;
}

}  // namespace

TEST_CASE("the C flown path agrees with the verifier's RK45 on real answers", "[runtime][flown]") {
  const Spec spec = rt_test::default_spec();
  const FlightModel model(spec);
  int compared_h = 0, compared_end = 0;
  double worst_h = 0, worst_end = 0;
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL, 5ULL, 7ULL, 11ULL, 19ULL, 23ULL, 42ULL, 97ULL}) {
    const Solved s = solve_seed(seed);
    INFO("seed " << seed);
    if (s.status != TG_STATUS_FEASIBLE) continue;
    // 1. Integration alone: the C end state against RK45 (1e-12) with the same
    // (runtime-recovered) controls, segment by segment as the verifier does.
    std::vector<double> per;
    const tg_flown_summary f = fly(s, 2.0, per);
    REQUIRE(f.ok == 1);
    Rk45State y{s.scenario.x0, s.scenario.y0, s.scenario.z0, s.scenario.v0, s.scenario.gamma0, s.scenario.psi0};
    Rk45Options tight;
    tight.rel_tol = tight.abs_tol = 1e-12;
    for (size_t i = 1; i < s.points.size(); ++i) {
      const OriginalControls u{s.points[i - 1].thrust, s.points[i - 1].bank, s.points[i - 1].alpha};
      const Rk45Rhs rhs = [&](double, const Rk45State& x) { return model.derivative(x, u); };
      REQUIRE(integrate_rk45(rhs, s.points[i - 1].t, s.points[i].t, y, tight).ok);
    }
    double end = 0;
    for (int k = 0; k < 3; ++k) end = std::max(end, std::fabs(y[k] - f.end_state[k]));
    for (int k = 3; k < 6; ++k) end = std::max(end, std::fabs(y[k] - f.end_state[k]));
    // Measured, worst over these answers (m, m/s, rad after ~10 s of flight):
    // 7.4e-7 at TG_FLOWN_STEP 0.025 s (1.1e-5 at 0.05, 1.3e-4 at 0.1, 4.9e-8
    // at 0.0125: fourth order).
    CHECK(end < 5e-6);
    worst_end = std::max(worst_end, end);
    ++compared_end;
    // 2. The flown minimum of h against the verifier's own (its recovery, its
    // RK45 at 1e-10 and dense output, 256 samples per segment + refinement):
    // exact on both sides when below both screens.
    const VerifyReport rep = verify_trajectory(spec, s.scenario, rt_test::to_trajectory(s.points, s.info));
    REQUIRE(rep.flown.computed);
    const double host = rep.flown.min_h;
    if (rep.flown.min_exact && host < 1.5) {
      INFO("host " << host << " runtime " << f.min_h);
      // Measured: at most 4.6e-8 in h (7.3e-7 at TG_FLOWN_STEP 0.05 s), far
      // below TG_FLOWN_CLEAR_LEVEL = 0.02 that the repair keeps.
      CHECK(std::fabs(host - f.min_h) < 1e-5);
      worst_h = std::max(worst_h, std::fabs(host - f.min_h));
      ++compared_h;
    }
    // 3. What the solve reported is the same check at the runtime's screen.
    if (s.info.flown_status == TG_FLOWN_CLEAR) CHECK(s.info.flown_min_h >= TG_FLOWN_CLEAR_LEVEL);
    CHECK(s.info.flown_min_h == Approx(std::min(f.min_h, TG_FLOWN_SCREEN_LEVEL)).margin(1e-12));
  }
  std::printf("flown path, C against RK45: %d end states (worst %.3g), %d flown minima (worst |dh| %.3g)\n",
              compared_end, worst_end, compared_h, worst_h);
  CHECK(compared_end >= 8);
  CHECK(compared_h >= 5);
}

TEST_CASE("seed 19: the flown path that entered a body is repaired", "[runtime][flown]") {
  // Before the repair this answer was feasible and its flown path entered an
  // obstacle by h = -0.34 (the only one of seeds 1..100; docs/benchmarks.md).
  // Without the repair this test fails: the verifier's flown judgement below.
  const Spec spec = rt_test::default_spec();
  const Solved s = solve_seed(19);
  REQUIRE(s.status == TG_STATUS_FEASIBLE);
  const VerifyReport rep = verify_trajectory(spec, s.scenario, rt_test::to_trajectory(s.points, s.info));
  INFO(rep.flown.judgement());
  CHECK(rep.feasible);
  REQUIRE(rep.flown.computed);
  CHECK_FALSE(rep.flown.enters);
  CHECK(rep.flown.min_h >= 0.0);
  CHECK(s.info.flown_status == TG_FLOWN_CLEAR);
  CHECK(s.info.flown_repairs >= 1);
  CHECK(s.info.flown_min_h >= TG_FLOWN_CLEAR_LEVEL);
}

TEST_CASE("a clear flown path needs no repair", "[runtime][flown]") {
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL, 4ULL}) {
    const Solved s = solve_seed(seed);
    INFO("seed " << seed);
    if (s.status != TG_STATUS_FEASIBLE) continue;
    if (s.info.flown_status == TG_FLOWN_CLEAR) CHECK(s.info.flown_repairs == 0);
  }
}

TEST_CASE("flown path of a trimmed straight flight and of a breakdown", "[runtime][flown]") {
  tg_vehicle veh;
  tg_spec_vehicle(&veh);
  // Level flight at 10 m/s: Eq. 9 inverted for a = wg = wp = 0 holds the
  // state, so the flown path is the straight line x = 10 t.
  std::vector<tg_point> pts(3);
  for (int i = 0; i < 3; ++i) {
    pts[i].x = 50.0 * i;
    pts[i].y = 0;
    pts[i].z = 10;
    pts[i].v = 10;
  }
  REQUIRE(tg_recover(pts.data(), 3, &veh, 0.0, 0.0) == 0);
  const double start[6] = {0, 0, 10, 10, 0, 0};
  tg_obstacle o{};
  o.center[0] = 50;
  o.center[1] = 3;
  o.center[2] = 10;
  for (int k = 0; k < 3; ++k) {
    o.semi_axes[k] = 2;
    o.exponents[k] = 2;
  }
  std::vector<double> scratch(TG_FLOWN_SCRATCH_DOUBLES), per(1);
  tg_flown_summary f{};
  REQUIRE(tg_flown_path(&veh, start, pts.data(), 3, &o, 1, 5.0, per.data(), scratch.data(), &f) == 1);
  CHECK(f.end_state[0] == Approx(100).margin(1e-9));
  CHECK(f.end_state[2] == Approx(10).margin(1e-9));
  // closest at (50, 0, 10): S = (3/2)^2, h = 2 ln 1.5, at t = 5 s
  CHECK(per[0] == Approx(2 * std::log(1.5)).margin(1e-9));
  CHECK(f.min_time == Approx(5.0).margin(1e-4));
  // screened: only known to be above the screen level
  REQUIRE(tg_flown_path(&veh, start, pts.data(), 3, &o, 1, 0.1, per.data(), scratch.data(), &f) == 1);
  CHECK(per[0] > 0.1);
  // No thrust at all and a steep start: the flight breaks down or stays finite,
  // never a false "ok" with a NaN.
  for (auto& p : pts) p.thrust = p.alpha = 0;
  const double dive[6] = {0, 0, 10, 10, -1.5, 0};
  tg_flown_path(&veh, dive, pts.data(), 3, &o, 1, 5.0, per.data(), scratch.data(), &f);
  if (f.ok) CHECK_FALSE(std::isnan(f.min_h));
}

TEST_CASE("what the runtime reports of the flown path is what the verifier finds", "[runtime][flown]") {
  // Seeds whose first verified point's flown path came within h < 0.02 of a
  // body (Monte Carlo 1..2000, `trajgen bench` rows with flown_repairs >= 1):
  // 165 is repaired in one round; 1854's round stalls, so its answer stays
  // feasible (formats.md's claim) with the flown entry reported, never hidden.
  const Spec spec = rt_test::default_spec();
  for (unsigned long long seed : {165ULL, 1854ULL}) {
    const Solved s = solve_seed(seed);
    INFO("seed " << seed << " flown_status " << s.info.flown_status << " min h " << s.info.flown_min_h);
    REQUIRE(s.status == TG_STATUS_FEASIBLE);
    const VerifyReport rep = verify_trajectory(spec, s.scenario, rt_test::to_trajectory(s.points, s.info));
    CHECK(rep.feasible);
    REQUIRE(rep.flown.computed);
    CHECK(s.info.flown_repairs >= 1);
    if (s.info.flown_status == TG_FLOWN_CLEAR) {
      CHECK_FALSE(rep.flown.enters);
      CHECK(rep.flown.min_h >= TG_FLOWN_CLEAR_LEVEL - 1e-5);
    } else {
      // not clear: the figure it reports is the verifier's flown minimum
      CHECK((s.info.flown_status == TG_FLOWN_NEAR || s.info.flown_status == TG_FLOWN_ENTERS));
      CHECK(s.info.flown_min_h == Approx(rep.flown.min_h).margin(1e-5));
      CHECK((s.info.flown_status == TG_FLOWN_ENTERS) == rep.flown.enters);
    }
  }
}
