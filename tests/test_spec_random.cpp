// The Monte Carlo draw of problem.md Sec. 5: reference vectors of the
// generators, fixed values for seed 1 (any change to the draw order or the
// arithmetic breaks every seeded experiment, so it must show here), ranges.
#include <catch2/catch.hpp>
#include <map>

#include "spec/random_stream.hpp"
#include "test_spec_helpers.hpp"

using trajgen::RandomStream;

TEST_CASE("splitmix64 and xoshiro256** match their reference outputs", "[random]") {
  std::uint64_t state = 0;
  CHECK(trajgen::splitmix64_next(state) == 0xe220a8397b1dcdafULL);
  CHECK(trajgen::splitmix64_next(state) == 0x6e789e6aa1b965f4ULL);
  RandomStream r = RandomStream::from_state({1, 2, 3, 4});
  CHECK(r.next() == 11520ULL);
  CHECK(r.next() == 0ULL);
  CHECK(r.next() == 1509978240ULL);
  CHECK(r.next() == 1215971899390074240ULL);
}

TEST_CASE("uniform draws stay in range and integers hit every value", "[random]") {
  RandomStream r(7);
  std::map<int, int> counts;
  for (int k = 0; k < 7000; ++k) {
    const double u = r.unit();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    const double x = r.uniform(-3.0, 5.0);
    REQUIRE(x >= -3.0);
    REQUIRE(x <= 5.0);
    ++counts[r.uniform_int(4, 10)];
  }
  REQUIRE(counts.size() == 7);
  CHECK(counts.begin()->first == 4);
  CHECK(counts.rbegin()->first == 10);
  for (const auto& c : counts) CHECK(std::abs(c.second - 1000) < 150);  // about 4.7 sigma
}

TEST_CASE("random_scenario(1) has fixed values", "[random]") {
  const trajgen::Scenario s = trajgen::random_scenario(1);
  REQUIRE(s.obstacles.size() == 17);
  int moving = 0;
  for (const auto& o : s.obstacles) moving += o.moving;
  CHECK(moving == 10);
  const trajgen::Obstacle& first = s.obstacles.front();
  CHECK(first.center[0] == 58.705285000986123);
  CHECK(first.center[1] == -8.693711836647644);
  CHECK(first.center[2] == 20.915352496798846);
  CHECK(first.semi_axes[0] == 6.4357203674443619);
  CHECK(first.semi_axes[2] == 8.8118444669061766);
  CHECK(first.exponents[0] == 8.9372198781488024);
  CHECK(first.exponents[2] == 9.4605795365674261);
  const trajgen::Obstacle& last = s.obstacles.back();
  CHECK(last.center[0] == 58.91525222305556);
  CHECK(last.speed == 1.8017444304123997);
  CHECK(last.heading == 0.87462539068835066);
  CHECK(last.path_angle == -0.089156936674431392);
  // Same seed, same scenario; another seed, another one.
  CHECK(trajgen::scenario_to_json(trajgen::random_scenario(1)) == trajgen::scenario_to_json(s));
  CHECK(trajgen::scenario_to_json(trajgen::random_scenario(2)) != trajgen::scenario_to_json(s));
}

TEST_CASE("1000 draws stay within the ranges of Sec. 5", "[random]") {
  const double pi = 3.141592653589793;
  std::map<int, int> stationary_counts, moving_counts;
  for (unsigned long long seed = 1; seed <= 1000; ++seed) {
    const trajgen::Scenario s = trajgen::random_scenario(seed);
    INFO("seed " << seed);
    REQUIRE_NOTHROW(trajgen::validate_scenario(s));
    CHECK(s.x0 == 0);
    CHECK(s.y0 == 0);
    CHECK(s.z0 == 10);
    CHECK(s.v0 == 8);
    CHECK(s.gamma0 == 0);
    CHECK(s.psi0 == 0);
    CHECK(s.xg == 100);
    CHECK(s.yg == 0);
    CHECK(s.zg == 10);
    CHECK(s.y_ref == 0);
    CHECK(s.z_ref == 10);
    int stationary = 0, moving = 0;
    for (const trajgen::Obstacle& o : s.obstacles) {
      // Stationary ones first, then the moving ones.
      if (o.moving) {
        ++moving;
      } else {
        REQUIRE(moving == 0);
        ++stationary;
      }
      REQUIRE(o.center[0] >= 30);
      REQUIRE(o.center[0] <= 80);
      REQUIRE(o.center[1] >= -40);
      REQUIRE(o.center[1] <= 40);
      REQUIRE(o.center[2] >= 0);
      REQUIRE(o.center[2] <= 30);
      for (int k = 0; k < 3; ++k) {
        REQUIRE(o.semi_axes[k] >= 5);
        REQUIRE(o.semi_axes[k] <= 15);
        REQUIRE(o.exponents[k] >= 2);
        REQUIRE(o.exponents[k] <= 10);
      }
      if (o.moving) {
        REQUIRE(o.speed >= 1);
        REQUIRE(o.speed <= 5);
        REQUIRE(o.heading >= -pi);
        REQUIRE(o.heading <= pi);
        REQUIRE(o.path_angle >= -pi / 2);
        REQUIRE(o.path_angle <= pi / 2);
      }
    }
    REQUIRE(stationary >= 4);
    REQUIRE(stationary <= 10);
    REQUIRE(moving >= 4);
    REQUIRE(moving <= 10);
    ++stationary_counts[stationary];
    ++moving_counts[moving];
  }
  // Uniform on 4..10: about 143 each.
  CHECK(stationary_counts.size() == 7);
  CHECK(moving_counts.size() == 7);
  for (const auto& c : stationary_counts) CHECK(c.second > 90);
  for (const auto& c : moving_counts) CHECK(c.second > 90);
}

TEST_CASE("random_scenario_valid: always valid, equal to the plain draw when that is valid", "[random]") {
  const trajgen::Spec spec = spec_test::paper_spec();
  for (unsigned long long seed = 1; seed <= 300; ++seed) {
    const trajgen::Scenario s = trajgen::random_scenario_valid(seed, spec);
    INFO("seed " << seed);
    REQUIRE_NOTHROW(trajgen::validate_scenario(s, &spec));
    const trajgen::Scenario plain = trajgen::random_scenario(seed);
    if (trajgen::first_obstacle_blocking_endpoints(plain, spec.clearance, spec.standoff) < 0)
      CHECK(trajgen::scenario_to_json(s) == trajgen::scenario_to_json(plain));
  }
  // Seed 48301 is one of the rare draws (2 in 200000) whose goal lies within a
  // stationary obstacle's clearance: the valid draw is the next one of its stream.
  const trajgen::Scenario blocked = trajgen::random_scenario(48301);
  CHECK(trajgen::first_obstacle_blocking_endpoints(blocked, spec.clearance, spec.standoff) >= 0);
  CHECK(!spec_test::error_of([&] { trajgen::validate_scenario(blocked, &spec); }).empty());
  const trajgen::Scenario redrawn = trajgen::random_scenario_valid(48301, spec);
  CHECK_NOTHROW(trajgen::validate_scenario(redrawn, &spec));
  CHECK(trajgen::scenario_to_json(redrawn) != trajgen::scenario_to_json(blocked));
}

TEST_CASE("random_scenario_valid refuses a spec that cannot hold the draw", "[random]") {
  trajgen::Spec spec = spec_test::paper_spec();
  spec.obstacle_capacity = 7;
  CHECK(spec_test::starts_with(spec_test::error_of([&] { trajgen::random_scenario_valid(1, spec); }),
                               "obstacle_capacity: random scenarios have 8 to 20 obstacles"));
  spec = spec_test::paper_spec();
  spec.obstacle_capacity = 8;  // only draws of exactly 4 + 4 fit: redrawn until one comes
  CHECK(trajgen::random_scenario_valid(1, spec).obstacles.size() == 8);
}

TEST_CASE("random_scenario_valid places the draw in the spec's bounds", "[random]") {
  trajgen::Spec spec = spec_test::paper_spec();
  spec.state_bounds.z = {20, 50};  // the paper's start z = 10 is out: once refused, now placed in the bounds
  const trajgen::Scenario s = trajgen::random_scenario_valid(1, spec);
  CHECK_NOTHROW(trajgen::validate_scenario(s, &spec));
  CHECK(s.z0 == Approx(20 + 10 * 30.0 / 50));  // the paper's z = 10 of [0, 50], mapped to [20, 50]
  CHECK(s.x0 == 0);                           // x and y bounds are the paper's: unchanged
  CHECK(s.xg == 100);
}
