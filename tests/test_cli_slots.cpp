// Obstacle slots (docs/scp_subproblem.md, "Obstacle slots"): the QP holds
// obstacle_slots clearance rows per point, the runtime assigns obstacles to
// them, and the final check still tests every obstacle at every point. Each
// case compiles a runtime for its own spec (RuntimeLibrary, as `trajgen
// solve` does) and verifies every answer independently.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "cli/runtime_library.hpp"
#include "cli/solve_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

namespace {

Spec spec_with(int slots, int capacity) {
  Spec s = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  s.name = "slots_k" + std::to_string(slots) + "_c" + std::to_string(capacity);
  s.obstacle_slots = slots;
  s.obstacle_capacity = capacity;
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
  // Never a claim the independent check refutes, whatever the slots did
  // (the claim is formats.md's, at the points: segment_clearance is not
  // enforced by the runtime yet).
  if (traj.status == "feasible") CHECK(report.points_feasible);
  return {traj.status, report.points_feasible, traj.iterations};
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
  CHECK_NOTHROW(validate_spec(s));
}
