// Hand-made scenarios for the runtime: a moving obstacle that crosses the
// reference line as the vehicle gets there, a start path through an
// obstacle's core, determinism, the caller-owned workspace, bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include "test_runtime_support.hpp"

using namespace trajgen;

namespace {

Obstacle sphere(double x, double y, double z, double r, double p) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {r, r, r};
  o.exponents = {p, p, p};
  return o;
}

struct Solved {
  int status;
  tg_solve_info info;
  std::vector<tg_point> points;
  VerifyReport report;
};

Solved solve(const Scenario& s) {
  rt_test::CScenario c = rt_test::to_c(s);
  Solved r{};
  r.points.resize(static_cast<size_t>(tg_points() + 2));
  r.status = tg_solve(&c.sc, r.points.data(), &r.info, nullptr, nullptr);
  r.report = verify_trajectory(rt_test::default_spec(), s, rt_test::to_trajectory(r.points, r.info));
  return r;
}

}  // namespace

TEST_CASE("a moving obstacle crossing the reference line is avoided", "[runtime]") {
  Scenario s;
  // At 8 m/s the vehicle is near x = 50 at t ~ 6 s; the obstacle, starting
  // 18 m to the side and moving at 3 m/s across the line, is there too.
  Obstacle o = sphere(50, -18, 10, 6, 2);
  o.moving = true;
  o.speed = 3.0;
  o.heading = 1.5707963267948966;
  o.path_angle = 0.0;
  s.obstacles.push_back(o);
  // With the obstacle frozen at its t = 0 place the straight line would be clear:
  // only the true times make this a conflict.
  const Solved r = solve(s);
  INFO(tg_status_name(r.status) << " violation " << r.info.max_violation);
  for (const auto& v : r.report.violations) UNSCOPED_INFO(v.detail);
  REQUIRE(r.status == TG_STATUS_FEASIBLE);
  CHECK(r.report.feasible);
  // the straight line at the vehicle's own times would have hit it
  double min_h = 1e9;
  for (int i = 1; i <= tg_points(); ++i) {
    const double x = 100.0 * i / (tg_points() + 1), t = x / 8.0;
    const auto c = o.center_at(t);
    const double d = std::hypot(std::hypot(x - c[0], 0 - c[1]), 10 - c[2]) / 6.0;
    min_h = std::min(min_h, std::log(d * d));
  }
  CHECK(min_h < 0.7);
}

TEST_CASE("a start path through the core of a high-exponent obstacle reaches feasibility", "[runtime]") {
  Scenario s;
  s.obstacles.push_back(sphere(50, 1, 10.5, 12, 10));  // S ~ 1e-20 on the line: exp(1/S) overflows
  const Solved r = solve(s);
  INFO(tg_status_name(r.status) << " violation " << r.info.max_violation);
  REQUIRE(r.status == TG_STATUS_FEASIBLE);
  CHECK(r.report.feasible);
  CHECK(std::isfinite(r.info.cost));
}

TEST_CASE("same input, same bits", "[runtime]") {
  const Scenario s = random_scenario_valid(4, rt_test::default_spec());
  const Solved a = solve(s), b = solve(s);
  CHECK(a.status == b.status);
  CHECK(a.info.iterations == b.info.iterations);
  REQUIRE(a.points.size() == b.points.size());
  CHECK(std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(tg_point)) == 0);
}

TEST_CASE("caller-owned workspace gives the same answer; bad input is refused", "[runtime]") {
  const Scenario s = random_scenario_valid(6, rt_test::default_spec());
  rt_test::CScenario c = rt_test::to_c(s);
  const Solved plain = solve(s);
  std::vector<double> ws(tg_workspace_size() / sizeof(double) + 1);
  std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
  tg_solve_info info{};
  const int st = tg_solve_with(ws.data(), ws.size() * sizeof(double), nullptr, &c.sc, pts.data(),
                               &info, nullptr, nullptr);
  CHECK(st == plain.status);
  CHECK(std::memcmp(pts.data(), plain.points.data(), pts.size() * sizeof(tg_point)) == 0);
  // too small a workspace, NULLs, too many obstacles, NaN, exponent below 2
  CHECK(tg_solve_with(ws.data(), 16, nullptr, &c.sc, pts.data(), &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  CHECK(tg_solve(nullptr, pts.data(), &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  CHECK(tg_solve(&c.sc, nullptr, &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  tg_scenario bad = c.sc;
  bad.n_obstacles = tg_obstacle_capacity() + 1;
  CHECK(tg_solve(&bad, pts.data(), &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  CHECK(info.status == TG_STATUS_BAD_INPUT);
  bad = c.sc;
  bad.start[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(tg_solve(&bad, pts.data(), &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  std::vector<tg_obstacle> obs = c.obstacles;
  obs[0].exponents[1] = 1.5;
  bad = c.sc;
  bad.obstacles = obs.data();
  CHECK(tg_solve(&bad, pts.data(), &info, nullptr, nullptr) == TG_STATUS_BAD_INPUT);
  CHECK(std::string(tg_status_name(TG_STATUS_FEASIBLE)) == "feasible");
  CHECK(std::string(tg_status_name(TG_STATUS_ITERATION_LIMIT)) == "iteration_limit");
  CHECK(std::string(tg_status_name(TG_STATUS_BAD_INPUT)) == "bad_input");
}

TEST_CASE("the observer sees every QP", "[runtime]") {
  const Scenario s = random_scenario_valid(2, rt_test::default_spec());
  rt_test::CScenario c = rt_test::to_c(s);
  std::vector<tg_point> pts(static_cast<size_t>(tg_points() + 2));
  tg_solve_info info{};
  int calls = 0;
  auto observer = [](void* ctx, const double*, const double*, const double*, const double*,
                     const double*, const double* h, const double* x, int) {
    ++*static_cast<int*>(ctx);
    CHECK(std::isfinite(h[0]));
    CHECK(std::isfinite(x[0]));
  };
  tg_solve(&c.sc, pts.data(), &info, observer, &calls);
  CHECK(calls == info.iterations);
  CHECK(calls >= 1);
}
