// The public interface of one spec (issue 10): generated/ascent_n30/trajgen_solver.h
// agrees with the library it declares, and tg_obstacle_velocity turns a
// scenario's speed / heading / path angle into the host's velocity vector.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>
#include "test_runtime_support.hpp"

extern "C" {
#include "trajgen_solver.h"
}

using namespace trajgen;

TEST_CASE("the public header's sizes are the library's", "[runtime]") {
  CHECK(ASCENT_N30_N == 30);
  CHECK(ascent_n30_points() == ASCENT_N30_N);
  CHECK(ASCENT_N30_TRAJECTORY_POINTS == ASCENT_N30_N + 2);
  CHECK(ascent_n30_obstacle_capacity() == ASCENT_N30_OBSTACLE_CAPACITY);
  CHECK(ascent_n30_workspace_size() <= static_cast<size_t>(ASCENT_N30_WORKSPACE_BYTES));
  CHECK(ASCENT_N30_WORKSPACE_DOUBLES * sizeof(double) >= static_cast<size_t>(ASCENT_N30_WORKSPACE_BYTES));
  CHECK(std::string(TG_SPEC_NAME) == "ascent_n30");
}

TEST_CASE("tg_obstacle_velocity is the host's conversion, bit for bit", "[runtime]") {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> speed(0.0, 50.0), angle(-7.0, 7.0);
  for (int k = 0; k < 1000; ++k) {
    Obstacle o;
    o.moving = true;
    o.speed = speed(rng);
    o.heading = angle(rng);
    o.path_angle = angle(rng) / 4;
    const auto host = o.velocity();
    double c[3] = {-1, -1, -1};
    tg_obstacle_velocity(o.speed, o.heading, o.path_angle, c);
    for (int i = 0; i < 3; ++i) REQUIRE(std::memcmp(&c[i], &host[i], sizeof(double)) == 0);
  }
  double v[3] = {1, 2, 3};
  tg_obstacle_velocity(0.0, 1.0, 0.5, v);
  CHECK((v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0));
  tg_obstacle_velocity(1.0, 0.0, 0.0, nullptr);  // no crash
}

TEST_CASE("a solve through the public names is the one through tg_solve_with", "[runtime]") {
  const Scenario s = load_scenario(std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json");
  rt_test::CScenario c = rt_test::to_c(s);
  static double ws[ASCENT_N30_WORKSPACE_DOUBLES];
  std::vector<tg_point> a(ASCENT_N30_TRAJECTORY_POINTS), b(ASCENT_N30_TRAJECTORY_POINTS);
  tg_solve_info ia{}, ib{};
  const int sa = ascent_n30_solve_with(ws, sizeof ws, nullptr, &c.sc, a.data(), &ia, nullptr, nullptr);
  const int sb = tg_solve(&c.sc, b.data(), &ib, nullptr, nullptr);
  CHECK(std::string(tg_status_name(sa)) == "feasible");
  CHECK(sa == sb);
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(tg_point)) == 0);
}
