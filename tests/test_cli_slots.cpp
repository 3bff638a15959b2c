// Obstacle slots (docs/scp_subproblem.md, "Obstacle slots"): the QP holds
// obstacle_slots clearance rows per point, the runtime assigns obstacles to
// them, and the final check still tests every obstacle at every point. Each
// case compiles a runtime for its own spec (RuntimeLibrary, as `trajgen
// solve` does) and verifies every answer independently.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "host/runtime_library.hpp"
#include "host/solve_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {

Spec spec_with(int slots, int capacity, int segment_slots = 2) {
  Spec s = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  s.name = "slots_k" + std::to_string(slots) + "_c" + std::to_string(capacity) + "_s" +
           std::to_string(segment_slots);
  s.obstacle_slots = slots;
  s.obstacle_capacity = capacity;
  s.segment_slots = segment_slots;
  validate_spec(s);
  return s;
}

Obstacle ball(double x, double y, double z, double r, double p = 2) {
  Obstacle o;
  o.center = {x, y, z};
  o.semi_axes = {r, r, r};
  o.exponents = {p, p, p};
  return o;
}

Scenario paper_ends() { return paper_endpoints(); }

struct Outcome {
  std::string status;
  bool verified = false;
  int iterations = 0;
};

Outcome solve_and_check(const Spec& spec, const Scenario& scenario) {
  validate_scenario(scenario, &spec);
  const RuntimeLibrary runtime(spec);
  const Trajectory traj = solve_scenario(runtime, scenario, nullptr);
  const VerifyReport report = verify_trajectory(spec, scenario, traj);
  INFO(spec.name << ": " << traj.status << " after " << traj.iterations << " QP solves");
  // Never a claim the independent check refutes (points and segments), whatever the slots did.
  if (traj.status == "feasible") CHECK(report.feasible);
  return {traj.status, report.feasible, traj.iterations};
}

}  // namespace

TEST_CASE("obstacles that do not fit in the slots are still avoided", "[slots]") {
  // Seven balls crowd the line around x = 50: more than K = 2 matter at the
  // same points, so some are outside the slots at every QP. The ones left
  // out but violated enter a slot at the next QP; the final check tests all.
  Scenario s = paper_ends();
  for (int k = 0; k < 7; ++k) s.obstacles.push_back(ball(40 + 3.0 * k, (k % 2 ? 4.0 : -4.0), 10 + (k % 3) - 1, 3.5));
  const Outcome o = solve_and_check(spec_with(2, 20), s);
  CHECK(o.status == "feasible");
  CHECK(o.verified);
}

TEST_CASE("one slot and two equidistant obstacles: no trading of the slot", "[slots]") {
  // Mirror images about the line: every point between them is as near one as
  // the other. With one slot the rule keeps the last holder until it is clear
  // by TG_SLOT_RELEASE; a loop that traded the slot would not converge.
  Scenario s = paper_ends();
  s.obstacles = {ball(50, 7, 10, 5), ball(50, -7, 10, 5)};
  const Outcome o = solve_and_check(spec_with(1, 20), s);
  CHECK(o.status == "feasible");
  CHECK(o.iterations <= 20);
}

TEST_CASE("100 obstacles with three slots", "[slots]") {
  // A field of 100 balls: most far from the line, twelve across it.
  Scenario s = paper_ends();
  for (int k = 0; k < 88; ++k) {
    const double x = 5.0 + (k % 22) * 4.5, side = (k / 22) % 2 ? 1.0 : -1.0;
    s.obstacles.push_back(ball(x, side * (30.0 + 5.0 * (k / 44)), 10 + (k % 5), 2.0 + (k % 3)));
  }
  for (int k = 0; k < 12; ++k) s.obstacles.push_back(ball(20 + 6.0 * k, (k % 2 ? 3.0 : -3.0), 10, 2.5, 4));
  REQUIRE(s.obstacles.size() == 100);
  const Outcome o = solve_and_check(spec_with(3, 100), s);
  CHECK(o.status == "feasible");
  CHECK(o.verified);
}

TEST_CASE("obstacle_slots is validated against the capacity", "[slots]") {
  Spec s = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  s.obstacle_slots = 0;
  CHECK_THROWS_WITH(validate_spec(s), Catch::Contains("obstacle_slots"));
  s.obstacle_slots = s.obstacle_capacity + 1;
  CHECK_THROWS_WITH(validate_spec(s), Catch::Contains("obstacle_slots"));
  s.obstacle_capacity = 0;
  s.obstacle_slots = 0;
  CHECK_THROWS_WITH(validate_spec(s), Catch::Contains("segment_slots"));  // nothing to hold either
  s.segment_slots = 0;
  CHECK_NOTHROW(validate_spec(s));
}

TEST_CASE("a thin wall between two clear points is never flown through", "[slots][segment]") {
  // A wall 0.6 m thick (p = 10) across the line, narrower than the 3.2 m
  // between points: the paper's straight start has every point clear of it
  // and a segment through its body, so a points-only check would accept it.
  // The final check tests the segments whatever the QP holds: with
  // segment_slots 0 any claim must still be clear along them; with segment
  // slots the QP holds the segment's clearance and the solve succeeds.
  Scenario s = paper_ends();
  Obstacle wall = ball(50, 0, 10, 15, 10);
  wall.semi_axes[0] = 0.3;
  s.obstacles = {wall};
  const Spec with_rows = spec_with(4, 20, 2), without_rows = spec_with(4, 20, 0);
  Trajectory straight;
  const int n = with_rows.points;
  for (int i = 0; i <= n + 1; ++i) {
    TrajectoryPoint p;
    p.x = 100.0 * i / (n + 1);
    p.y = 0;
    p.z = 10;
    p.v = 8;
    p.t = p.x / 8.0;
    straight.points.push_back(p);
  }
  // the independent check: every point of the line is clear, a segment crosses the wall's body
  const VerifyReport line = verify_trajectory(with_rows, s, straight);
  CHECK(line.summary_of("clearance").violated == 0);
  CHECK(line.min_segment_margin < -1.0);
  for (const Spec* spec : {&without_rows, &with_rows}) {
    // solve_and_check: any claim passes the whole check, segments included
    const Outcome o = solve_and_check(*spec, s);
    INFO(spec->name << " " << o.status);
    if (spec == &with_rows) CHECK(o.status == "feasible");
  }
}
