// The scenario generators for a spec whose bounds are not the paper's
// (issue 10, item 4): a faster vehicle (v in [15, 25] m/s) in a larger,
// shifted box. The paper's start (8 m/s at (0, 0, 10)) is outside it, so the
// generators used to refuse the spec; now they place the paper's geometry in
// its bounds (spec/scenario_frame.hpp), and every draw is valid for it.
#include <catch2/catch.hpp>

#include <cmath>

#include "spec/hard_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/scenario_frame.hpp"
#include "test_spec_helpers.hpp"

using namespace trajgen;

namespace {

// tests/specs/fast_box_n10.json: ascent_n10 with x [-20, 600] (5.59x the
// paper's 111 m), y [100, 500] (4x, shifted), z [20, 170] (3x), v [15, 25] and
// turn_margin 0.25 (below g cos(gamma_max) / v_hi = 0.277).
Spec fast_spec() { return load_spec(spec_test::source_path("tests/specs/fast_box_n10.json")); }

// Valid as the reader sees it: through JSON, against the spec.
void require_valid(const Scenario& s, const Spec& spec) {
  REQUIRE_NOTHROW(parse_scenario(scenario_to_json(s), &spec));
}

}  // namespace

TEST_CASE("the paper's frame is the identity", "[spec][frame]") {
  const ScenarioFrame paper;
  const Scenario e = paper.endpoints();
  CHECK(e.x0 == 0);
  CHECK(e.y0 == 0);
  CHECK(e.z0 == 10);
  CHECK(e.v0 == 8);
  CHECK(e.gamma0 == 0);
  CHECK(e.psi0 == 0);
  CHECK(e.xg == 100);
  CHECK(e.yg == 0);
  CHECK(e.zg == 10);
  CHECK(e.y_ref == 0);
  CHECK(e.z_ref == 10);
  for (int a = 0; a < 3; ++a) CHECK(paper.length(a, 7.25) == 7.25);
  CHECK(paper.speed(3.5) == 3.5);
  CHECK(paper.time(12.5) == 12.5);
  // And the frame of the paper's spec is the paper's frame.
  const ScenarioFrame of_spec(spec_test::paper_spec().state_bounds);
  CHECK(of_spec.position(1, -40) == -40);
  CHECK(of_spec.position(2, 30) == 30);
}

TEST_CASE("a spec with other bounds: the frame maps the paper's geometry into them", "[spec][frame]") {
  const Spec spec = fast_spec();
  // What the generators did before: the paper's fixed start is refused.
  CHECK(spec_test::error_of([&] { validate_scenario(paper_endpoints(), &spec); }).find("start.") == 0);
  const ScenarioFrame f(spec.state_bounds);
  const Scenario e = f.endpoints();
  CHECK(e.x0 == Approx(-20 + 1 * 620.0 / 111));
  CHECK(e.xg == Approx(-20 + 101 * 620.0 / 111));
  CHECK(e.y0 == Approx(300));
  CHECK(e.yg == Approx(300));
  CHECK(e.z0 == Approx(20 + 10 * 3.0));
  CHECK(e.v0 == 15);
  CHECK(e.y_ref == e.y0);
  CHECK(e.z_ref == e.z0);
  CHECK(f.length(0, 1) == Approx(620.0 / 111));
  CHECK(f.length(1, 1) == Approx(4));
  CHECK(f.length(2, 1) == Approx(3));
  CHECK(f.speed(1) == Approx(15.0 / 8));
  CHECK(f.time(1) == Approx((620.0 / 111) / (15.0 / 8)));
  REQUIRE_NOTHROW(validate_scenario(e, &spec));
}

TEST_CASE("a spec with other bounds: Monte Carlo draws are valid and scaled", "[spec][frame]") {
  const Spec spec = fast_spec();
  const ScenarioFrame f(spec.state_bounds);
  for (unsigned long long seed = 1; seed <= 300; ++seed) {
    INFO("seed " << seed);
    const Scenario s = random_scenario_valid(seed, spec);
    require_valid(s, spec);
    const Scenario e = f.endpoints();
    REQUIRE(s.x0 == e.x0);
    REQUIRE(s.xg == e.xg);
    REQUIRE(s.v0 == 15);
    REQUIRE(s.obstacles.size() >= 8);
    REQUIRE(s.obstacles.size() <= 20);
    for (const Obstacle& o : s.obstacles) {
      for (int a = 0; a < 3; ++a) {
        REQUIRE(o.semi_axes[a] >= f.length(a, 5));
        REQUIRE(o.semi_axes[a] <= f.length(a, 15));
      }
      REQUIRE(o.center[0] >= f.position(0, 30));
      REQUIRE(o.center[0] <= f.position(0, 80));
      REQUIRE(o.center[1] >= f.position(1, -40));
      REQUIRE(o.center[1] <= f.position(1, 40));
      REQUIRE(o.center[2] >= f.position(2, 0));
      REQUIRE(o.center[2] <= f.position(2, 30));
      if (o.moving) {
        REQUIRE(o.speed >= 15.0 / 8 * 1);
        REQUIRE(o.speed <= 15.0 / 8 * 5);
      }
    }
  }
}

TEST_CASE("a spec with other bounds: adversarial and hard draws are valid", "[spec][frame]") {
  const Spec spec = fast_spec();
  const ScenarioFrame f(spec.state_bounds);
  for (unsigned long long seed = 1; seed <= 120; ++seed) {  // 20 of each family
    INFO("adversarial seed " << seed << " (" << adversarial_family(seed) << ")");
    require_valid(adversarial_scenario_valid(seed, spec), spec);
  }
  for (unsigned long long seed = 1; seed <= 60; ++seed) {
    INFO("hard seed " << seed);
    const Scenario s = hard_scenario_valid(seed, spec);
    require_valid(s, spec);
    REQUIRE(s.x0 == f.endpoints().x0);
    int moving = 0, crossing = 0;
    for (const Obstacle& o : s.obstacles) {
      if (!o.moving) continue;
      ++moving;
      double t = 0, fraction = 0;
      // Crossing the line within the flight window, times scaled by the frame.
      if (line_crossing(s, o, t, fraction) && t >= f.time(HardScenarioLimits::kMinCrossTime) - 1e-9 &&
          t <= f.time(HardScenarioLimits::kMaxCrossTime) + 1e-9)
        ++crossing;
    }
    REQUIRE(moving >= HardScenarioLimits::kMinMoving);
    REQUIRE(crossing == moving);
  }
}
