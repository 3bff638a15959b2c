// The corridor start (runtime/tg_corridor.h): the search finds the one gap
// of a wall, keeps off a moving obstacle at the times the path meets it,
// draws the straight line when nothing is in the way, and is deterministic;
// the resampling keeps the ends and spaces the points equally in arc length.
// Every judgement here is independent of the search: the obstacles' h along
// the whole returned polyline, densely sampled at its own times.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>
#include "model/runtime_wcet.hpp"
extern "C" {
#include "tg_corridor.h"
#include "tg_model.h"
}

namespace {

struct Field {
  std::vector<tg_obstacle> obstacles;
  tg_scenario sc{};
  std::vector<double> level, reach;
  Field() {
    const double start[6] = {0, 0, 10, 8, 0, 0}, goal[3] = {100, 0, 10};
    std::memcpy(sc.start, start, sizeof start);
    std::memcpy(sc.goal, goal, sizeof goal);
  }
  void add(const tg_obstacle& o) { obstacles.push_back(o); }
  const tg_scenario* scenario() {
    sc.obstacles = obstacles.data();
    sc.n_obstacles = static_cast<int>(obstacles.size());
    level.assign(obstacles.size(), 0.7);
    reach.assign(3 * obstacles.size() + 3, 0.0);
    return &sc;
  }
};

tg_obstacle box(double x, double y, double z, double a, double b, double c, double p) {
  tg_obstacle o{};
  const double ctr[3] = {x, y, z}, ax[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    o.center[k] = ctr[k];
    o.semi_axes[k] = ax[k];
    o.exponents[k] = p;
  }
  return o;
}

tg_corridor_scratch scratch_for_paper_box() {
  tg_corridor_scratch s{};
  const double lo[3] = {-1, -50, 0}, hi[3] = {110, 50, 50};
  std::memcpy(s.box_lo, lo, sizeof lo);
  std::memcpy(s.box_hi, hi, sizeof hi);
  return s;
}

// Smallest h - level along the polyline, flown at `speed` from t = 0, 200 samples a leg.
double worst_margin(const tg_scenario* sc, const std::vector<double>& level, const double* corners, double speed) {
  double worst = HUGE_VAL, t = 0.0;
  for (int i = 0; i + 1 < TG_CORRIDOR_CORNERS; ++i) {
    const double* a = &corners[3 * i];
    const double* b = &corners[3 * (i + 1)];
    const double len = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                 (b[2] - a[2]) * (b[2] - a[2]));
    for (int s = 0; s <= 200; ++s) {
      const double u = s / 200.0, p[3] = {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])};
      for (int j = 0; j < sc->n_obstacles; ++j)
        worst = std::min(worst, tg_obstacle_clearance(&sc->obstacles[j], p, t + u * len / speed, nullptr) - level[j]);
    }
    t += len / speed;
  }
  return worst;
}

}  // namespace

TEST_CASE("corridor: nothing in the way gives the straight line", "[corridor]") {
  Field f;
  const tg_scenario* sc = f.scenario();
  tg_corridor_scratch s = scratch_for_paper_box();
  double corners[3 * TG_CORRIDOR_CORNERS];
  REQUIRE(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners) == 0);
  for (int i = 0; i < TG_CORRIDOR_CORNERS; ++i) {
    CHECK(corners[3 * i] == Approx(100.0 * i / (TG_CORRIDOR_CORNERS - 1)).margin(1e-12));
    CHECK(corners[3 * i + 1] == Approx(0.0).margin(1e-12));
    CHECK(corners[3 * i + 2] == Approx(10.0).margin(1e-12));
  }
  CHECK(corners[0] == 0.0);  // the ends exactly
  CHECK(corners[3 * (TG_CORRIDOR_CORNERS - 1)] == 100.0);
}

TEST_CASE("corridor: a wall across the line is passed through its one gap", "[corridor]") {
  // Boxes (p = 10) 8 m wide side by side at x = 50 across y in [-48, 48],
  // the one at y = +24 left out: a gap the straight line and its mirror miss.
  Field f;
  for (int k = -6; k <= 6; ++k)
    if (k != 3) f.add(box(50, 8.0 * k, 25, 3, 4, 30, 10));
  const tg_scenario* sc = f.scenario();
  tg_corridor_scratch s = scratch_for_paper_box();
  double corners[3 * TG_CORRIDOR_CORNERS];
  REQUIRE(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners) > 0);
  CHECK(worst_margin(sc, f.level, corners, 8.0) > 0.0);
  // It goes through the gap: the corner nearest the wall is near y = 24.
  const int mid = (TG_CORRIDOR_CORNERS - 1) / 2;
  CHECK(corners[3 * mid] == Approx(50.0).margin(1e-9));
  CHECK(std::fabs(corners[3 * mid + 1] - 24.0) < 4.0);
  // Deterministic: the same bits again.
  double again[3 * TG_CORRIDOR_CORNERS];
  tg_corridor_scratch s2 = scratch_for_paper_box();
  REQUIRE(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s2, f.reach.data(), again) > 0);
  CHECK(std::memcmp(corners, again, sizeof corners) == 0);
}

TEST_CASE("corridor: a moving obstacle is avoided at the times the path meets it", "[corridor]") {
  // A body crossing the line at x = 50: it is at y = 0 when a path flown at
  // 8 m/s gets there (t = 50 / 8), so the straight line meets it; at t = 0
  // it is 40 m away (the line looks clear at the wrong time).
  Field f;
  tg_obstacle o = box(50, -40, 10, 6, 6, 6, 2);
  o.velocity[1] = 40.0 / (50.0 / 8.0);
  f.add(o);
  const tg_scenario* sc = f.scenario();
  const double on_line[3] = {50, 0, 10};
  REQUIRE(tg_obstacle_clearance(&f.obstacles[0], on_line, 50.0 / 8.0, nullptr) < 0.0);
  tg_corridor_scratch s = scratch_for_paper_box();
  double corners[3 * TG_CORRIDOR_CORNERS];
  REQUIRE(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners) > 0);
  CHECK(worst_margin(sc, f.level, corners, 8.0) > 0.0);
}

TEST_CASE("corridor: a goal behind a wall with no gap still gets a path, the cheapest", "[corridor]") {
  // The search's walls are soft: it always returns its cheapest path, and
  // the SCP and the final check decide feasibility.
  Field f;
  f.add(box(50, 0, 25, 3, 60, 60, 10));
  const tg_scenario* sc = f.scenario();
  tg_corridor_scratch s = scratch_for_paper_box();
  double corners[3 * TG_CORRIDOR_CORNERS];
  REQUIRE(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners) > 0);
  CHECK(worst_margin(sc, f.level, corners, 8.0) < 0.0);
}

TEST_CASE("corridor: degenerate input is refused", "[corridor]") {
  Field f;
  f.sc.goal[0] = f.sc.start[0];
  f.sc.goal[1] = f.sc.start[1];
  f.sc.goal[2] = f.sc.start[2];
  const tg_scenario* sc = f.scenario();
  tg_corridor_scratch s = scratch_for_paper_box();
  double corners[3 * TG_CORRIDOR_CORNERS] = {0};
  CHECK(tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners) == -1);
  Field g;
  CHECK(tg_corridor_path(g.scenario(), g.level.data(), 0.5, 0.0, &s, g.reach.data(), corners) == -1);
}

TEST_CASE("polyline resampling: exact ends, equal arc length", "[corridor]") {
  const double corners[12] = {0, 0, 0, 3, 0, 0, 3, 4, 0, 3, 4, 12};  // legs 3, 4, 12: length 19
  const int n = 20;
  std::vector<double> pts(3 * n);
  tg_polyline_resample(corners, 4, n, pts.data());
  CHECK(pts[0] == 0.0);
  CHECK(pts[3 * (n - 1)] == 3.0);
  CHECK(pts[3 * (n - 1) + 1] == 4.0);
  CHECK(pts[3 * (n - 1) + 2] == 12.0);
  // Point i is at arc length 19 i / 19 = i: on leg 1 for i <= 3, leg 2 for i <= 7, then leg 3.
  for (int i = 0; i < n; ++i) {
    const double s = i, x = s <= 3 ? s : 3, y = s <= 3 ? 0 : (s <= 7 ? s - 3 : 4), z = s <= 7 ? 0 : s - 7;
    CHECK(pts[3 * i] == Approx(x).margin(1e-12));
    CHECK(pts[3 * i + 1] == Approx(y).margin(1e-12));
    CHECK(pts[3 * i + 2] == Approx(z).margin(1e-12));
  }
}

TEST_CASE("corridor: the WCET model's edge count is the search's own", "[corridor][wcet]") {
  // One obstacle near every point (huge, far off the grid), every cell
  // usable: each costed edge evaluates it twice.
  Field f;
  tg_obstacle o = box(50, 1e4, 10, 1000, 1000, 1000, 2);
  f.add(o);
  const tg_scenario* sc = f.scenario();
  f.level[0] = 1e3;
  tg_corridor_scratch s{};
  for (int k = 0; k < 3; ++k) {
    s.box_lo[k] = -1e9;
    s.box_hi[k] = 1e9;
  }
  double corners[3 * TG_CORRIDOR_CORNERS];
  const long evaluations = tg_corridor_path(sc, f.level.data(), 0.5, 8.0, &s, f.reach.data(), corners);
  CHECK(evaluations == 2 * trajgen::corridor_edges());
}
