// The public interface of one spec (issue 10): generated/ascent_n30/trajgen_solver.h
// agrees with the library it declares, and tg_obstacle_velocity turns a
// scenario's speed / heading / path angle into the host's velocity vector.
#include <catch2/catch.hpp>

#include <cstddef>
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

TEST_CASE("tg_abi_layout lists every public struct with its C sizes and offsets", "[runtime]") {
  int count = 0;
  const tg_abi_field* rows = tg_abi_layout(&count);
  REQUIRE(rows != nullptr);
  REQUIRE(count > 0);
  CHECK(tg_abi_layout(nullptr) == rows);
  const auto size_of = [&](const char* type) -> size_t {
    for (int i = 0; i < count; ++i)
      if (std::strcmp(rows[i].type, type) == 0 && rows[i].field == nullptr) return rows[i].size;
    return 0;
  };
  const auto field = [&](const char* type, const char* name) -> const tg_abi_field* {
    for (int i = 0; i < count; ++i)
      if (std::strcmp(rows[i].type, type) == 0 && rows[i].field && std::strcmp(rows[i].field, name) == 0)
        return &rows[i];
    return nullptr;
  };
  CHECK(size_of("tg_obstacle") == sizeof(tg_obstacle));
  CHECK(size_of("tg_scenario") == sizeof(tg_scenario));
  CHECK(size_of("tg_point") == sizeof(tg_point));
  CHECK(size_of("tg_solve_info") == sizeof(tg_solve_info));
  CHECK(size_of("tg_scp_settings") == sizeof(tg_scp_settings));
  CHECK(size_of("tg_abi_field") == sizeof(tg_abi_field));
  REQUIRE(field("tg_point", "alpha") != nullptr);
  CHECK(field("tg_point", "alpha")->offset == offsetof(tg_point, alpha));
  REQUIRE(field("tg_scenario", "obstacles") != nullptr);
  CHECK(field("tg_scenario", "obstacles")->offset == offsetof(tg_scenario, obstacles));
  CHECK(field("tg_scenario", "obstacles")->size == sizeof(void*));
  REQUIRE(field("tg_scp_settings", "qp_iteration_budget") != nullptr);
  CHECK(field("tg_scp_settings", "qp_iteration_budget")->offset == offsetof(tg_scp_settings, qp_iteration_budget));
  // Every field row lies inside its struct, in declaration order.
  for (int i = 1; i < count; ++i)
    if (rows[i].field) {
      CHECK(rows[i].offset + rows[i].size <= size_of(rows[i].type));
      if (rows[i - 1].field && std::strcmp(rows[i - 1].type, rows[i].type) == 0)
        CHECK(rows[i - 1].offset + rows[i - 1].size <= rows[i].offset);
    }
}
