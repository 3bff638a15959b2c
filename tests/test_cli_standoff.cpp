// A solve with a metric standoff (spec "standoff"): compiled for its own
// spec as `trajgen solve` does, the answer passes the whole check at the
// stricter levels and its flown path stays out of every body.
#include <catch2/catch.hpp>

#include <string>
#include "host/runtime_library.hpp"
#include "host/solve_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "verify/verifier.hpp"

using namespace trajgen;

TEST_CASE("a solve with a 1 m standoff keeps it", "[cli][standoff]") {
  Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  spec.name = "standoff_1m";
  spec.standoff = 1.0;
  validate_spec(spec);
  const Scenario scenario =
      load_scenario(std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json", &spec);
  const RuntimeLibrary runtime(spec);
  const Trajectory traj = solve_scenario(runtime, scenario, nullptr);
  REQUIRE(traj.status == "feasible");
  const VerifyReport report = verify_trajectory(spec, scenario, traj);
  CHECK(report.feasible);  // every point and segment at h >= its obstacle's level
  // the level really is stricter than eps_s for these obstacles
  bool stricter = false;
  for (const Obstacle& o : scenario.obstacles) stricter |= clearance_level(o, spec.clearance, 1.0) > spec.clearance;
  CHECK(stricter);
  CHECK(report.flown.computed);
  CHECK_FALSE(report.flown.enters);
}
