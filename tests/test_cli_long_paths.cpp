// Paths of any length (issue 8, item 6): the paper's N = 30 stretched over a
// 300 m and a 1 km flight. The points are then 10 m and 32 m apart, so the
// segments' own clearance rows are what keeps the path clear between them;
// each answer must pass the whole check (points and segments) and fly clear
// with its recovered controls. Each case compiles a runtime for its spec.
#include <catch2/catch.hpp>

#include <string>

#include "host/runtime_library.hpp"
#include "host/solve_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/scenario_warnings.hpp"
#include "spec/spec.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {

Obstacle body(double x, double y, double z, double a, double p) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {a, a, a};
  o.exponents = {p, p, p};
  return o;
}

// The example scenario's obstacles spread along a path of `length` metres.
Scenario stretched(double length) {
  const double f = length / 100.0;
  Scenario s;
  s.xg = length;
  s.obstacles = {body(25 * f, 3, 10, 6, 2), body(72 * f, -6, 10, 7, 4), body(50 * f, 2, 10, 4, 10)};
  Obstacle crossing = body(60 * f, -20, 10, 5, 2);
  crossing.moving = true;
  crossing.speed = 4;
  crossing.heading = 1.5707963267948966;
  s.obstacles.push_back(crossing);
  return s;
}

}  // namespace

TEST_CASE("300 m and 1 km paths come out clear along the segments and when flown", "[long]") {
  for (const double length : {300.0, 1000.0}) {
    Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
    spec.name = "long_" + std::to_string(static_cast<int>(length));
    spec.state_bounds.x.hi = length + 10;
    validate_spec(spec);
    const Scenario scenario = stretched(length);
    validate_scenario(scenario, &spec);
    const RuntimeLibrary runtime(spec);
    const Trajectory traj = solve_scenario(runtime, scenario, nullptr);
    const VerifyReport report = verify_trajectory(spec, scenario, traj);
    INFO(spec.name << ": " << traj.status << " after " << traj.iterations << " QP solves");
    REQUIRE(traj.status == "feasible");
    CHECK(report.feasible);  // points and segments
    CHECK(report.summary_of("segment_clearance").violated == 0);
    CHECK(report.flown.computed);
    CHECK_FALSE(report.flown.enters);
    CHECK(report.flyability.max_deviation < 3.0);
  }
}

TEST_CASE("a warning when the segments outgrow the obstacles", "[long]") {
  Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  spec.state_bounds.x.hi = 1010;
  // 1 km at N = 30: 32 m segments against a 4 m semi-axis
  const std::vector<std::string> w = scenario_warnings(stretched(1000), spec);
  REQUIRE(w.size() == 1);
  CHECK(w[0].find("obstacle 2") != std::string::npos);
  CHECK(w[0].find("124 points") != std::string::npos);  // 1000 m / 8 m segments
  // the paper's 100 m at N = 30: 3.2 m segments, nothing to say
  CHECK(scenario_warnings(stretched(100), spec).empty());
}
