// The hard scenario generator (generator/spec/hard_scenario.hpp): the same
// scenario for the same seed, valid for the spec, and with the properties
// issue 9 asks for, on seeds 1..200 (those of the committed reference and more).
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "spec/hard_scenario.hpp"

using namespace trajgen;
using L = HardScenarioLimits;

namespace {

const Spec& spec_n30() {
  static const Spec spec = load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  return spec;
}

double distance(const std::array<double, 3>& a, double x, double y, double z) {
  return std::sqrt((a[0] - x) * (a[0] - x) + (a[1] - y) * (a[1] - y) + (a[2] - z) * (a[2] - z));
}

}  // namespace

TEST_CASE("hard scenarios are deterministic in the seed", "[spec][hard]") {
  const Spec& spec = spec_n30();
  std::set<std::string> distinct;
  for (unsigned long long seed = 1; seed <= 20; ++seed) {
    const std::string a = scenario_to_json(hard_scenario_valid(seed, spec)).dump();
    const std::string b = scenario_to_json(hard_scenario_valid(seed, spec)).dump();
    INFO("seed " << seed);
    REQUIRE(a == b);
    distinct.insert(a);
  }
  CHECK(distinct.size() == 20);
  // Pinned: a change of the draws changes bench/results/hard_reference.json.
  const Scenario s1 = hard_scenario_valid(1, spec);
  REQUIRE(s1.obstacles.size() == 20u);
  CHECK(s1.obstacles[0].semi_axes[0] == 6.8780284903832625);
  CHECK(s1.obstacles.back().center[1] == 9.2889260689119126);
}

TEST_CASE("hard scenarios are valid and have the stated properties", "[spec][hard]") {
  const Spec& spec = spec_n30();
  double largest_axis = 0, largest_exponent = 0;
  for (unsigned long long seed = 1; seed <= 200; ++seed) {
    INFO("seed " << seed);
    const Scenario s = hard_scenario_valid(seed, spec);
    // Valid: the reader accepts what the generator writes, against the spec.
    REQUIRE_NOTHROW(parse_scenario(scenario_to_json(s), &spec));
    const int n = static_cast<int>(s.obstacles.size());
    REQUIRE(n >= L::kMinObstacles);
    REQUIRE(n <= L::kMaxObstacles);
    int moving = 0, crossing = 0, near = 0;
    for (const Obstacle& o : s.obstacles) {
      for (int a = 0; a < 3; ++a) {
        REQUIRE(o.semi_axes[a] >= L::kMinSemiAxis);
        REQUIRE(o.semi_axes[a] <= L::kMaxSemiAxis);
        REQUIRE(o.exponents[a] >= L::kMinExponent);
        REQUIRE(o.exponents[a] <= L::kMaxExponent);
        largest_axis = std::fmax(largest_axis, o.semi_axes[a]);
        largest_exponent = std::fmax(largest_exponent, o.exponents[a]);
      }
      if (o.moving) {
        ++moving;
        double t = 0, f = 0;
        if (line_crossing(s, o, t, f) && t >= L::kMinCrossTime - 1e-9 && t <= L::kMaxCrossTime + 1e-9 &&
            f >= L::kMinCrossFraction - 1e-9 && f <= L::kMaxCrossFraction + 1e-9)
          ++crossing;
      } else if (std::fmin(distance(o.center, s.x0, s.y0, s.z0), distance(o.center, s.xg, s.yg, s.zg)) <=
                 L::kNearDistance) {
        ++near;
      }
    }
    REQUIRE(moving >= L::kMinMoving);
    REQUIRE(moving <= L::kMaxMoving);
    REQUIRE(crossing == moving);  // every moving obstacle crosses the line in the flight window
    REQUIRE(near >= L::kMinNearEnds);
  }
  // The ranges are used up to their ends, not only allowed.
  CHECK(largest_axis > 24.0);
  CHECK(largest_exponent > 9.9);
}

TEST_CASE("the line-crossing test is not vacuous", "[spec][hard]") {
  const Scenario s = paper_endpoints();
  Obstacle o;
  o.semi_axes = {5, 5, 5};
  o.exponents = {2, 2, 2};
  o.moving = true;
  o.speed = 2.0;
  o.heading = 1.5707963267948966;  // +y
  o.center = {40, -10, 10};         // on the line at t = 5 s, fraction 0.4
  double t = 0, f = 0;
  REQUIRE(line_crossing(s, o, t, f));
  CHECK(t == Approx(5.0));
  CHECK(f == Approx(0.4));
  o.center = {40, -10, 12};  // 2 m above: never on the line
  CHECK_FALSE(line_crossing(s, o, t, f));
}

TEST_CASE("a spec without room for 20 obstacles is refused, naming the field", "[spec][hard]") {
  Spec spec = spec_n30();
  spec.obstacle_capacity = 19;
  REQUIRE_THROWS_WITH(hard_scenario_valid(1, spec), Catch::Contains("obstacle_capacity"));
}
