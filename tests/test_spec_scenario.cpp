// Scenario parsing and validation, alone and against the paper's spec.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::dotted;
using spec_test::scenario_error;
using spec_test::starts_with;

namespace {

json example() { return spec_test::read_json("problems/scenarios/example.json"); }

// A scenario with the paper's endpoints and the given obstacles.
json with_obstacles(const json& obstacles) {
  json j = example();
  j["obstacles"] = obstacles;
  return j;
}

json sphere(double x, double y, double z, double r) {
  return {{"center", {x, y, z}}, {"semi_axes", {r, r, r}}, {"exponents", {2, 2, 2}}};
}

}  // namespace

TEST_CASE("the example scenarios load against every problem spec", "[scenario]") {
  for (const char* name : {"example", "crossing", "slalom"}) {
    for (int n : {5, 10, 15, 20, 30}) {
      const trajgen::Spec spec =
          trajgen::load_spec(spec_test::source_path("problems/ascent_n" + std::to_string(n) + ".json"));
      INFO(name << " with N = " << n);
      CHECK_NOTHROW(trajgen::load_scenario(spec_test::source_path(std::string("problems/scenarios/") + name + ".json"), &spec));
    }
  }
  const trajgen::Scenario s = trajgen::parse_scenario(example());
  REQUIRE(s.obstacles.size() == 4);
  CHECK(!s.obstacles[0].moving);
  CHECK(!s.obstacles[1].moving);
  CHECK(s.obstacles[2].moving);
  CHECK(s.obstacles[3].moving);
  CHECK(s.x0 == 0);
  CHECK(s.z0 == 10);
  CHECK(s.v0 == 8);
  CHECK(s.xg == 100);
  CHECK(s.z_ref == 10);
}

TEST_CASE("the example obstacles block the straight line, so avoidance shows", "[scenario]") {
  // Flying the reference line at 9 m/s, each obstacle is entered at some time.
  for (const char* name : {"example", "crossing", "slalom"}) {
    const trajgen::Scenario s =
        trajgen::load_scenario(spec_test::source_path(std::string("problems/scenarios/") + name + ".json"));
    for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
      double deepest = 1e300;
      for (int step = 0; step <= 200; ++step) {
        const double x = 0.5 * step;
        deepest = std::min(deepest, trajgen::obstacle_clearance(s.obstacles[k], {x, 0.0, 10.0}, x / 9.0));
      }
      INFO(name << " obstacle " << k);
      CHECK(deepest < 0);
    }
  }
}

TEST_CASE("scenario round trip: JSON -> struct -> JSON is the identity", "[scenario]") {
  for (const char* name : {"example", "crossing", "slalom"}) {
    const json j = spec_test::read_json(std::string("problems/scenarios/") + name + ".json");
    CHECK(trajgen::scenario_to_json(trajgen::parse_scenario(j)) == j);
  }
}

TEST_CASE("scenario: every missing field is named", "[scenario]") {
  const json good = example();
  for (const auto& leaf : spec_test::leaves_of(good)) {
    if (leaf.parent_pointer().back() == "velocity") continue;  // velocity is optional as a whole, below
    json bad = good;
    json& parent = bad[leaf.parent_pointer()];
    if (parent.is_array()) continue;  // triples: wrong length, below
    parent.erase(leaf.back());
    const std::string message = scenario_error(bad);
    INFO(leaf.to_string() << " -> " << message);
    CHECK(message == dotted(leaf) + ": missing (required field)");
  }
  for (const char* field : {"speed", "heading", "path_angle"}) {
    json bad = good;
    bad["obstacles"][2]["velocity"].erase(field);
    CHECK(scenario_error(bad) == std::string("obstacles[2].velocity.") + field + ": missing (required field)");
  }
  json bad = good;
  bad.erase("obstacles");
  CHECK(scenario_error(bad) == "obstacles: missing (required field)");
  bad = good;
  bad["obstacles"][0]["center"] = {55, 3};
  CHECK(scenario_error(bad) == "obstacles[0].center: must be an array of 3 numbers, not an array of 2");
  bad["obstacles"][0]["center"] = {55, 3, 1, 2};
  CHECK(scenario_error(bad) == "obstacles[0].center: must be an array of 3 numbers, not an array of 4");
}

TEST_CASE("scenario: unknown fields are refused in every object", "[scenario]") {
  const json good = example();
  for (const auto& object : spec_test::objects_of(good)) {
    json bad = good;
    bad[object]["zzz_unknown"] = 0;
    INFO(object.to_string());
    CHECK(scenario_error(bad) == dotted(object / "zzz_unknown") + ": unknown field");
  }
  json bad = good;
  bad["obstacles"][0]["semi_axis"] = bad["obstacles"][0]["semi_axes"];
  CHECK(scenario_error(bad) == "obstacles[0].semi_axis: unknown field (did you mean \"semi_axes\"?)");
}

TEST_CASE("scenario: wrong types and non-finite numbers are named", "[scenario]") {
  const json good = example();
  for (const auto& leaf : spec_test::leaves_of(good)) {
    for (const json& wrong : {json("1"), json(false), json(nullptr), json::object()}) {
      json bad = good;
      bad[leaf] = wrong;
      const std::string message = scenario_error(bad);
      INFO(leaf.to_string() << " -> " << message);
      CHECK(starts_with(message, dotted(leaf) + ": must be a number"));
    }
    json bad = good;
    bad[leaf] = std::numeric_limits<double>::quiet_NaN();
    CHECK(starts_with(scenario_error(bad), dotted(leaf) + ": must be finite"));
    bad[leaf] = -std::numeric_limits<double>::infinity();
    CHECK(starts_with(scenario_error(bad), dotted(leaf) + ": must be finite"));
  }
  CHECK(scenario_error(with_obstacles(json::object())) == "obstacles: must be an array, not an object");
  CHECK(scenario_error(with_obstacles(json::array({1}))) == "obstacles[0]: must be an object, not an integer");
}

TEST_CASE("validate_scenario refuses NaN in a struct built in C++", "[scenario]") {
  trajgen::Scenario s = trajgen::parse_scenario(example());
  s.obstacles[1].semi_axes[2] = std::nan("");
  CHECK(starts_with(spec_test::error_of([&] { trajgen::validate_scenario(s); }), "obstacles[1].semi_axes[2]: must be finite"));
  s = trajgen::parse_scenario(example());
  s.v0 = std::numeric_limits<double>::infinity();
  CHECK(starts_with(spec_test::error_of([&] { trajgen::validate_scenario(s); }), "start.v: must be finite"));
}

TEST_CASE("scenario: values outside their sense", "[scenario]") {
  const auto with = [](const std::string& pointer, const json& value) {
    json j = example();
    j[json::json_pointer(pointer)] = value;
    return scenario_error(j);
  };
  CHECK(with("/obstacles/0/semi_axes/1", -2) == "obstacles[0].semi_axes[1]: must be within [0.001, 1000000] (got -2)");
  CHECK(with("/obstacles/0/semi_axes/0", 0) == "obstacles[0].semi_axes[0]: must be within [0.001, 1000000] (got 0)");
  // the overflow cases of the false-feasible report: refused by range
  CHECK(with("/obstacles/0/semi_axes/0", 1e-308) == "obstacles[0].semi_axes[0]: must be within [0.001, 1000000] (got 1e-308)");
  CHECK(with("/obstacles/0/center/0", -1e308) == "obstacles[0].center[0]: must be within [-1000000, 1000000] (got -1e+308)");
  CHECK(with("/obstacles/2/velocity/speed", 1e308) == "obstacles[2].velocity.speed: must be within [0, 1000] (got 1e+308)");
  CHECK(with("/reference/y", 2e6) == "reference.y: must be within [-1000000, 1000000] (got 2000000)");
  CHECK(with("/obstacles/1/exponents/2", 1.5) == "obstacles[1].exponents[2]: must be within [2, 100] (got 1.5)");
  CHECK(with("/obstacles/1/exponents/2", 101) == "obstacles[1].exponents[2]: must be within [2, 100] (got 101)");
  CHECK(with("/obstacles/1/exponents/2", 2).empty());
  CHECK(with("/obstacles/2/velocity/speed", -1) == "obstacles[2].velocity.speed: must be within [0, 1000] (got -1)");
  CHECK(starts_with(with("/obstacles/2/velocity/heading", 4), "obstacles[2].velocity.heading: must be within [-3.14"));
  CHECK(starts_with(with("/obstacles/2/velocity/path_angle", 2), "obstacles[2].velocity.path_angle: must be within [-1.57"));
  CHECK(with("/start/v", 0) == "start.v: must be > 0 (got 0)");
  CHECK(starts_with(with("/start/gamma", 1.6), "start.gamma: must be within (-1.57"));
  CHECK(starts_with(with("/start/psi", -3.5), "start.psi: must be within [-3.14"));
  json same = example();
  same["goal"] = {{"x", 0}, {"y", 0}, {"z", 10}};
  CHECK(starts_with(scenario_error(same), "goal: must differ from the start"));
  CHECK(scenario_error(with_obstacles(json::array())).empty());
}

TEST_CASE("scenario against a spec: capacity, state bounds", "[scenario]") {
  const trajgen::Spec spec = spec_test::paper_spec();
  json many = json::array();
  for (int k = 0; k < 21; ++k) many.push_back(sphere(40 + k, 30, 40, 2));
  CHECK(scenario_error(with_obstacles(many)).empty());  // fine without a spec
  CHECK(scenario_error(with_obstacles(many), &spec) ==
        "obstacles: 21 obstacles, more than the obstacle_capacity 20 of spec \"ascent_n30\"");
  many.erase(20);
  CHECK(scenario_error(with_obstacles(many), &spec).empty());

  const auto with = [&](const std::string& pointer, const json& value) {
    json j = example();
    j[json::json_pointer(pointer)] = value;
    return scenario_error(j, &spec);
  };
  CHECK(with("/start/x", -5) == "start.x: -5 is outside the spec's state_bounds.x [-1, 110]");
  CHECK(with("/start/y", 51) == "start.y: 51 is outside the spec's state_bounds.y [-50, 50]");
  CHECK(with("/start/v", 13) == "start.v: 13 is outside the spec's state_bounds.v [8, 12]");
  CHECK(with("/start/v", 7.9) == "start.v: 7.9 is outside the spec's state_bounds.v [8, 12]");
  CHECK(starts_with(with("/start/gamma", 1.0), "start.gamma: 1 is outside the spec's state_bounds.gamma"));
  CHECK(with("/goal/z", 60) == "goal.z: 60 is outside the spec's state_bounds.z [0, 50]");
  CHECK(with("/goal/x", 111) == "goal.x: 111 is outside the spec's state_bounds.x [-1, 110]");
  json no_spec = example();
  no_spec["start"]["gamma"] = 1.0;
  CHECK(scenario_error(no_spec).empty());
}

TEST_CASE("scenario against a spec: start or goal inside an obstacle's clearance", "[scenario]") {
  const trajgen::Spec spec = spec_test::paper_spec();
  // The start at the centre of obstacle 1.
  json j = with_obstacles({sphere(60, 30, 30, 5), sphere(0, 0, 10, 5)});
  CHECK(starts_with(scenario_error(j, &spec), "obstacles[1]: the start (0, 0, 10) lies within this obstacle's clearance"));
  CHECK(scenario_error(j).empty());  // only a spec knows the clearance
  // Distance 1.5 radii: h = ln 2.25 = 0.81 > eps_s = 0.7, clear.
  j = with_obstacles(json::array({sphere(1.5 * 4, 0, 10, 4)}));
  CHECK(scenario_error(j, &spec).empty());
  // Distance 1.3 radii: outside the obstacle (h > 0) but within the clearance, h = ln 1.69 = 0.52 < 0.7.
  j = with_obstacles(json::array({sphere(1.3 * 4, 0, 10, 4)}));
  CHECK(scenario_error(j, &spec) == "obstacles[0]: the start (0, 0, 10) lies within this obstacle's clearance "
                                    "(h = 0.524729 < clearance 0.7 at t = 0)");
  // The goal inside a stationary obstacle.
  j = with_obstacles({sphere(30, 30, 30, 5), sphere(100, 2, 10, 5)});
  CHECK(scenario_error(j, &spec) == "obstacles[1]: the goal (100, 0, 10) lies within this obstacle's clearance "
                                    "(h = -1.83258 < clearance 0.7)");
  // A moving obstacle over the goal at t = 0 will have moved on by the arrival: accepted.
  json moving = sphere(100, 2, 10, 5);
  moving["velocity"] = {{"speed", 3}, {"heading", 0}, {"path_angle", 0}};
  CHECK(scenario_error(with_obstacles(json::array({moving})), &spec).empty());
  // A moving obstacle at the start at t = 0 is refused.
  moving["center"] = {1, 0, 10};
  CHECK(starts_with(scenario_error(with_obstacles(json::array({moving})), &spec), "obstacles[0]: the start"));
}

TEST_CASE("obstacle geometry: velocity, centre at t, level set", "[scenario]") {
  trajgen::Obstacle o;
  o.center = {10, 20, 30};
  o.semi_axes = {2, 4, 8};
  o.exponents = {2, 4, 2};
  CHECK(o.center_at(5.0) == o.center);  // stationary
  o.moving = true;
  o.speed = 2;
  o.heading = 3.141592653589793 / 2;
  o.path_angle = 0;
  const auto v = o.velocity();
  CHECK(v[0] == Approx(0).margin(1e-15));
  CHECK(v[1] == Approx(2));
  CHECK(v[2] == 0);
  CHECK(o.center_at(3)[1] == Approx(26));
  // |2/2|^2 + |4/4|^4 + |0|^2 = 2 at t = 0 from point (12, 24, 30).
  CHECK(trajgen::superellipsoid_level(o, {12, 24, 30}, 0) == Approx(2));
  CHECK(trajgen::obstacle_clearance(o, {12, 24, 30}, 0) == Approx(std::log(2.0)));
  CHECK(trajgen::obstacle_clearance(o, o.center_at(7), 7) == -std::numeric_limits<double>::infinity());
}
