// The Ipopt peer on problems with known answers, the Eq. 3 cost on a
// trajectory with a known integral, and the SVG charts.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "ipopt/solve_with_ipopt.hpp"
#include "report/eq3_cost.hpp"
#include "report/svg_chart.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {
Spec small_spec() { return load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n5.json"); }
}  // namespace

TEST_CASE("without obstacles Ipopt reaches the equal-spacing straight line", "[ipopt]") {
  const Spec spec = small_spec();
  Scenario s;  // the paper's start, goal and reference line
  const Trajectory t = ipopt::solve_with_ipopt(spec, s);
  REQUIRE(t.status == "feasible");
  REQUIRE(t.extra.at("ipopt_status") == "Solve_Succeeded");
  const double lower_bound = spec.weights.kappa * 100.0 * 100.0 / (spec.points + 1);
  REQUIRE(t.cost == Approx(lower_bound).epsilon(1e-6));
  REQUIRE(t.points.size() == static_cast<size_t>(spec.points + 2));
  for (size_t i = 1; i + 1 < t.points.size(); ++i) {
    REQUIRE(t.points[i].x == Approx(100.0 * i / (spec.points + 1)).margin(1e-5));
    REQUIRE(std::fabs(t.points[i].y) < 1e-5);
    REQUIRE(t.points[i].z == Approx(10.0).margin(1e-5));
  }
}

TEST_CASE("an obstacle on the line is avoided and the answer verifies", "[ipopt]") {
  const Spec spec = small_spec();
  Scenario s;
  Obstacle o;
  o.center = {50, 1, 10};
  o.semi_axes = {8, 8, 8};
  o.exponents = {2, 2, 2};
  s.obstacles = {o};
  // Start the NLP where it is defined: the paper's start (x equally spaced
  // on the line) puts P_3 at x = 50, 1 m from the centre, S = 1/64, and
  // exp(64) is still finite, so Ipopt must work its way out.
  const Trajectory t = ipopt::solve_with_ipopt(spec, s);
  INFO("status " << t.status);
  REQUIRE(t.status == "feasible");
  const VerifyReport r = verify_trajectory(spec, s, t);
  REQUIRE(r.points_feasible);  // the NLP constrains the points only
  REQUIRE(r.min_clearance_margin >= -1e-6);
  REQUIRE(t.cost > spec.weights.kappa * 100.0 * 100.0 / (spec.points + 1));
}

TEST_CASE("a start deep inside an obstacle is reported as Ipopt says, not hidden", "[ipopt]") {
  const Spec spec = small_spec();
  Scenario s;
  Obstacle o;
  o.center = {100.0 * 3 / 6, 0, 10};  // exactly at P_3 of the start: S = 0, h = -inf
  o.semi_axes = {10, 10, 10};
  o.exponents = {2, 2, 2};
  s.obstacles = {o};
  const Trajectory t = ipopt::solve_with_ipopt(spec, s);
  REQUIRE(t.status == "Invalid_Number_Detected");
  REQUIRE(t.iterations == 0);
}

TEST_CASE("Eq. 3 cost of a constant-speed offset line is beta * offset^2 * time", "[report]") {
  Scenario s;  // reference y = 0, z = 10
  Trajectory t;
  const int n = 4;
  for (int i = 0; i <= n + 1; ++i) {
    TrajectoryPoint p;
    p.x = 100.0 * i / (n + 1);
    p.y = 1.5;
    p.z = 10;
    p.v = 10;
    t.points.push_back(p);
  }
  // 100 m at 10 m/s: 10 s at beta (1.5)^2 = 2 * 2.25.
  REQUIRE(bench::eq3_cost(s, t) == Approx(45.0).epsilon(1e-12));
  // 8 -> 12 m/s over the first 50 m (5 s), then 12 m/s (v_{N+1} := v_N) for 50 m.
  Trajectory u;
  for (double x : {0.0, 50.0, 100.0}) {
    TrajectoryPoint p;
    p.x = x;
    p.y = 1.5;
    p.z = 10;
    p.v = x == 0 ? 8 : 12;
    u.points.push_back(p);
  }
  u.points.back().v = 0;  // ignored: the goal flies at v_N
  REQUIRE(bench::eq3_cost(s, u) == Approx(4.5 * (5.0 + 50.0 / 12.0)).epsilon(1e-12));
  // The robustness term adds: an obstacle near the path raises the cost.
  Obstacle o;
  o.center = {50, 8, 10};
  o.semi_axes = {5, 5, 5};
  o.exponents = {2, 2, 2};
  s.obstacles = {o};
  REQUIRE(bench::eq3_cost(s, t) > 45.0);
}

TEST_CASE("charts are SVG with axes, labels and a legend", "[report]") {
  bench::Chart c{"Solve time", "seed", "time [ms]", true, false,
                 {{"trajgen", "#1f77b4", {1, 2, 3}, {0.5, 2, 40}, false},
                  {"Ipopt", "#d62728", {1, 2, 3}, {100, NAN, 3000}, false}}};
  const std::string svg = bench::chart_svg(c);
  REQUIRE(svg.rfind("<svg", 0) == 0);
  REQUIRE(svg.find("trajgen") != std::string::npos);
  REQUIRE(svg.find("Ipopt") != std::string::npos);
  REQUIRE(svg.find("(log scale)") != std::string::npos);
  REQUIRE(svg.find(">1000<") != std::string::npos);  // a decade tick
  REQUIRE(svg.find("nan") == std::string::npos);
  const std::string path = "/tmp/trajgen_test_histogram.svg";
  bench::write_histogram_svg(path, "Ad", "Ad [m]", {{"a", "red", {0.1, 0.2, 0.2, 0.9}, {}, false}}, 4);
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  REQUIRE(ss.str().find("<polyline") != std::string::npos);
  REQUIRE(ss.str().find("scenarios") != std::string::npos);
}
