// Spec parsing and validation: every kind of bad field is refused with a
// message that starts with the field's JSON path.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "spec/json_file.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::dotted;
using spec_test::spec_error;
using spec_test::starts_with;
using trajgen::InputError;

TEST_CASE("all problem files load and describe the paper's vehicle", "[spec]") {
  for (int n : {5, 10, 15, 20, 30}) {
    const std::string name = "ascent_n" + std::to_string(n);
    const trajgen::Spec s = trajgen::load_spec(spec_test::source_path("problems/" + name + ".json"));
    CHECK(s.name == name);
    CHECK(s.points == n);
    CHECK(s.obstacle_capacity == 20);
    // Same physics as the struct defaults, which are Tables 1-6.
    CHECK(trajgen::spec_to_json(s).at("vehicle") == trajgen::spec_to_json(trajgen::Spec{}).at("vehicle"));
    CHECK(s.vehicle.induced_drag_factor() == Approx(0.045).epsilon(0.002));
    CHECK(trajgen::turn_margin_gravity_limit(s) == Approx(0.5781).epsilon(1e-4));
    CHECK(s.turn_margin == 0.4);
    CHECK(s.clearance == 0.7);
  }
}

TEST_CASE("spec round trip: JSON -> struct -> JSON is the identity", "[spec]") {
  const json j = spec_test::paper_spec_json();
  CHECK(trajgen::spec_to_json(trajgen::parse_spec(j)) == j);
}

TEST_CASE("every missing field is named", "[spec]") {
  const json good = spec_test::paper_spec_json();
  REQUIRE(spec_error(good).empty());
  for (const auto& leaf : spec_test::leaves_of(good)) {
    json bad = good;
    bad[leaf.parent_pointer()].erase(leaf.back());
    const std::string message = spec_error(bad);
    INFO(leaf.to_string() << " -> " << message);
    CHECK(message == dotted(leaf) + ": missing (required field)");
  }
  for (const char* object : {"vehicle", "state_bounds", "control_bounds", "weights", "qp", "scp"}) {
    json bad = good;
    bad.erase(object);
    CHECK(spec_error(bad) == std::string(object) + ": missing (required field)");
  }
}

TEST_CASE("an unknown field is refused in every object, with a hint for near misses", "[spec]") {
  const json good = spec_test::paper_spec_json();
  for (const auto& object : spec_test::objects_of(good)) {
    json bad = good;
    bad[object]["zzz_unknown"] = 1;
    const std::string message = spec_error(bad);
    INFO(object.to_string() << " -> " << message);
    CHECK(message == dotted(object / "zzz_unknown") + ": unknown field");
  }
  json typo = good;
  typo["vehicle"]["mas"] = typo["vehicle"]["mass"];
  typo["vehicle"].erase("mass");
  CHECK(spec_error(typo) == "vehicle.mas: unknown field (did you mean \"mass\"?)");
}

TEST_CASE("every field of the wrong type is named", "[spec]") {
  const json good = spec_test::paper_spec_json();
  for (const auto& leaf : spec_test::leaves_of(good)) {
    for (const json& wrong : {json("nan"), json(true), json::array(), json(nullptr)}) {
      json bad = good;
      if (good[leaf].is_string() && wrong.is_string()) continue;
      bad[leaf] = wrong;
      const std::string message = spec_error(bad);
      INFO(leaf.to_string() << " = " << wrong.dump() << " -> " << message);
      CHECK(starts_with(message, dotted(leaf) + ": must be "));
    }
  }
  json bad = good;
  bad["vehicle"] = 1;
  CHECK(spec_error(bad) == "vehicle: must be an object, not an integer");
  CHECK(starts_with(spec_error(json::array()), "(top level): must be an object"));
}

TEST_CASE("integers must be written as integers and fit", "[spec]") {
  json bad = spec_test::paper_spec_json();
  bad["points"] = 30.0;
  CHECK(spec_error(bad) == "points: must be an integer, not a number");
  bad["points"] = 30.5;
  CHECK(starts_with(spec_error(bad), "points: must be an integer"));
  bad["points"] = 1e12;
  CHECK(starts_with(spec_error(bad), "points: must be an integer"));
  bad["points"] = 4000000000LL;
  CHECK(starts_with(spec_error(bad), "points: integer out of range"));
  bad = spec_test::paper_spec_json();
  bad["qp"]["max_iterations"] = 18446744073709551615ULL;
  CHECK(starts_with(spec_error(bad), "qp.max_iterations: integer out of range"));
}

TEST_CASE("NaN and Inf are refused in every number, from JSON values built in C++", "[spec]") {
  const json good = spec_test::paper_spec_json();
  for (const auto& leaf : spec_test::leaves_of(good)) {
    if (!good[leaf].is_number_float()) continue;
    for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
      json bad = good;
      bad[leaf] = v;
      const std::string message = spec_error(bad);
      INFO(leaf.to_string() << " -> " << message);
      CHECK(starts_with(message, dotted(leaf) + ": must be finite"));
    }
  }
}

TEST_CASE("NaN and Inf are refused by validate_spec on a struct", "[spec]") {
  const double nan = std::nan("");
  trajgen::Spec s = spec_test::paper_spec();
  REQUIRE_NOTHROW(trajgen::validate_spec(s));
  s.vehicle.mass = nan;
  CHECK(spec_test::error_of([&] { trajgen::validate_spec(s); }) == "vehicle.mass: must be finite (got nan)");
  s = spec_test::paper_spec();
  s.state_bounds.y.hi = std::numeric_limits<double>::infinity();
  CHECK(starts_with(spec_test::error_of([&] { trajgen::validate_spec(s); }), "state_bounds.y.hi: must be finite"));
  s = spec_test::paper_spec();
  s.turn_margin = nan;
  CHECK(starts_with(spec_test::error_of([&] { trajgen::validate_spec(s); }), "turn_margin: must be finite"));
  s = spec_test::paper_spec();
  s.weights.kappa = nan;
  CHECK(starts_with(spec_test::error_of([&] { trajgen::validate_spec(s); }), "weights.kappa: must be finite"));
}

TEST_CASE("JSON text with overflowing numbers, NaN literals or duplicate keys is refused", "[spec]") {
  using trajgen::parse_json_text;
  CHECK(starts_with(spec_test::error_of([] { parse_json_text("{\"mass\": 1e999}", "f.json"); }),
                    "f.json: not valid JSON"));
  CHECK(starts_with(spec_test::error_of([] { parse_json_text("{\"mass\": NaN}", "f.json"); }), "f.json: not valid JSON"));
  CHECK(spec_test::error_of([] { parse_json_text("{\"a\": {\"mass\": 1, \"mass\": 2}}", "f.json"); }) ==
        "f.json: a.mass: duplicate key \"mass\"");
  // The same key in different objects is fine.
  CHECK(spec_test::error_of([] { parse_json_text("{\"a\": {\"lo\": 1}, \"b\": {\"lo\": 2}, \"c\": [{\"lo\": 3}]}", "f"); })
            .empty());
}

TEST_CASE("load_spec names the file and the field", "[spec]") {
  CHECK(spec_test::error_of([] { trajgen::load_spec("/nonexistent/none.json"); }) ==
        "/nonexistent/none.json: cannot open file");
  const std::string directory = spec_test::fresh_directory();
  const std::string path = directory + "/spec.json";
  {
    json bad = spec_test::paper_spec_json();
    bad["vehicle"]["mass"] = -1;
    std::ofstream(path) << bad.dump();
  }
  CHECK(spec_test::error_of([&] { trajgen::load_spec(path); }) == path + ": vehicle.mass: must be > 0 (got -1)");
  std::ofstream(path) << "{\"name\": ";
  CHECK(starts_with(spec_test::error_of([&] { trajgen::load_spec(path); }), path + ": not valid JSON"));
  std::remove(path.c_str());
  std::remove(directory.c_str());
}

namespace {
// Sets one field of the paper's spec and returns the error.
std::string with(const std::string& pointer, const json& value) {
  json j = spec_test::paper_spec_json();
  j[json::json_pointer(pointer)] = value;
  return spec_error(j);
}
}  // namespace

TEST_CASE("out-of-range values are refused, naming the field", "[spec]") {
  CHECK(with("/points", 0) == "points: must be an integer from 1 to 200 (got 0)");
  CHECK(with("/points", 201) == "points: must be an integer from 1 to 200 (got 201)");
  CHECK(with("/points", 1).empty());
  CHECK(with("/points", 200).empty());
  CHECK(with("/obstacle_capacity", -1) == "obstacle_capacity: must be an integer from 0 to 1000 (got -1)");
  CHECK(with("/obstacle_capacity", 1001) == "obstacle_capacity: must be an integer from 0 to 1000 (got 1001)");
  CHECK(with("/obstacle_capacity", 3) == "obstacle_slots: must be an integer from 1 to 3 (got 4)");
  CHECK(with("/obstacle_slots", 0) == "obstacle_slots: must be an integer from 1 to 20 (got 0)");
  CHECK(with("/obstacle_capacity", 0) == "obstacle_slots: must be an integer from 0 to 0 (got 4)");
  CHECK(with("/segment_slots", -1) == "segment_slots: must be an integer from 0 to 20 (got -1)");
  CHECK(with("/segment_slots", 21) == "segment_slots: must be an integer from 0 to 20 (got 21)");
  CHECK(with("/segment_slots", 0) == "");
  CHECK(with("/standoff", -0.1) == "standoff: must be within [0, 100] (got -0.1)");
  CHECK(with("/standoff", 101) == "standoff: must be within [0, 100] (got 101)");
  CHECK(with("/standoff", 2.5) == "");
  for (const char* field : {"mass", "air_density", "wing_area", "gravity", "wingspan", "oswald_efficiency", "cl_alpha"}) {
    CHECK(with(std::string("/vehicle/") + field, 0) == std::string("vehicle.") + field + ": must be > 0 (got 0)");
    CHECK(starts_with(with(std::string("/vehicle/") + field, -1.5), std::string("vehicle.") + field + ": must be > 0"));
  }
  CHECK(with("/vehicle/cd0", -0.01) == "vehicle.cd0: must be >= 0 (got -0.01)");
  CHECK(with("/vehicle/cd0", 0).empty());
  CHECK(starts_with(with("/vehicle/oswald_efficiency", 1.2), "vehicle.oswald_efficiency: must be within [0, 1]"));
}

TEST_CASE("intervals: lo < hi, and the shapes Table 4 assumes", "[spec]") {
  CHECK(with("/state_bounds/x/lo", 120) == "state_bounds.x: lo (120) must be < hi (110)");
  CHECK(with("/state_bounds/z/hi", 0) == "state_bounds.z: lo (0) must be < hi (0)");
  CHECK(with("/state_bounds/v/lo", 0) == "state_bounds.v.lo: must be > 0 (got 0)");
  CHECK(starts_with(with("/state_bounds/gamma/hi", 1.6), "state_bounds.gamma.hi: must be within (-1.57"));
  CHECK(starts_with(with("/state_bounds/gamma/lo", -1.5707963267948966), "state_bounds.gamma.lo: must be within"));
  CHECK(starts_with(with("/state_bounds/psi/hi", 3.2), "state_bounds.psi.hi: must be within [-3.14"));
  CHECK(with("/control_bounds/alpha/lo", 0.01) == "control_bounds.alpha.lo: must be 0, as Table 4 assumes (got 0.01)");
  CHECK(starts_with(with("/control_bounds/alpha/hi", 1.6), "control_bounds.alpha.hi: must be within (0, 1.57"));
  CHECK(starts_with(with("/control_bounds/bank/lo", -0.5), "control_bounds.bank: must be symmetric"));
  CHECK(starts_with(with("/control_bounds/thrust/lo", 0.5), "control_bounds.thrust.lo: must be 0"));
  CHECK(starts_with(with("/control_bounds/thrust/hi", 0), "control_bounds.thrust: lo (0) must be < hi (0)"));
}

TEST_CASE("turn_margin: positive and below the Table 4 limits", "[spec]") {
  // min g cos(gamma) / v = 9.81 cos(pi/4) / 12 = 0.5781 for the paper's bounds.
  CHECK(with("/turn_margin", 0.57).empty());
  const std::string too_big = with("/turn_margin", 0.58);
  CHECK(starts_with(too_big, "turn_margin: must be < 0.578"));
  CHECK(too_big.find("g cos(gamma) / v") != std::string::npos);
  CHECK(with("/turn_margin", 0) == "turn_margin: must be > 0 (got 0)");
  // Slower top speed raises the gravity limit; then the lift limit (1.47 at 8 m/s) applies.
  json j = spec_test::paper_spec_json();
  j["state_bounds"]["v"] = {{"lo", 2}, {"hi", 3}};
  j["turn_margin"] = 0.5;  // gravity limit 2.3, lift limit 0.37
  CHECK(starts_with(spec_error(j), "turn_margin: must be < 0.367"));
}

TEST_CASE("weights, clearance and solver settings", "[spec]") {
  for (const char* w : {"kappa", "beta", "eta", "robustness"}) {
    CHECK(with(std::string("/weights/") + w, -0.1) == std::string("weights.") + w + ": must be >= 0 (got -0.1)");
    CHECK(with(std::string("/weights/") + w, 0).empty());
  }
  CHECK(with("/clearance", 0) == "clearance: must be > 0 (got 0)");
  CHECK(with("/qp/max_iterations", 0) == "qp.max_iterations: must be an integer from 1 to 1000 (got 0)");
  CHECK(starts_with(with("/qp/tolerance", 0), "qp.tolerance: must be within"));
  CHECK(starts_with(with("/qp/tolerance", 0.1), "qp.tolerance: must be within"));
  CHECK(with("/scp/max_iterations", 1001) == "scp.max_iterations: must be an integer from 1 to 1000 (got 1001)");
  CHECK(with("/scp/trust_radius", 0) == "scp.trust_radius: must be > 0 (got 0)");
  CHECK(with("/scp/penalty", -1) == "scp.penalty: must be > 0 (got -1)");
  CHECK(starts_with(with("/scp/tolerance", 1e-5), "scp.tolerance: must be within [1e-14, 1e-06]"));
  CHECK(with("/scp/tolerance", 1e-6).empty());
}

TEST_CASE("name: a C identifier that is not a keyword", "[spec]") {
  for (const char* bad : {"", "3abc", "a-b", "a b", "int", "_private", "__x", "na\xc3\xafve"}) {
    INFO(bad);
    CHECK(starts_with(with("/name", bad), "name: must be a C identifier"));
  }
  CHECK(starts_with(with("/name", std::string(65, 'a')), "name: must be a C identifier"));
  CHECK(with("/name", std::string(64, 'a')).empty());
  CHECK(with("/name", "Ascent_2").empty());
}
