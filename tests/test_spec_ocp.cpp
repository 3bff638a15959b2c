// The optimal-control spec kind ("kind": "ocp_lgl", spec/ocp_spec.hpp):
// problems/ocp_n30.json is the paper's; every bad field is refused with a
// message that starts with its JSON path; the kinds keep to their parsers.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "spec/json_file.hpp"
#include "spec/ocp_spec.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::dotted;
using spec_test::error_of;
using spec_test::starts_with;

namespace {

json ocp_json() { return spec_test::read_json("problems/ocp_n30.json"); }
std::string ocp_error(const json& j) {
  return error_of([&] { trajgen::parse_ocp_spec(j); });
}

}  // namespace

TEST_CASE("ocp_n30.json: the paper's OCP (N = 30, Table 5 weights, the ascent_n30 vehicle and bounds)", "[spec][ocp]") {
  const trajgen::OcpSpec s = trajgen::load_ocp_spec(spec_test::source_path("problems/ocp_n30.json"));
  CHECK(s.name == "ocp_n30");
  CHECK(s.nodes == 30);
  CHECK(s.weights.beta == 2.0);
  CHECK(s.weights.eta == 2.0);
  CHECK(s.weights.robustness == 0.5);
  CHECK(s.clearance == 0.7);
  CHECK(s.turn_margin == 0.4);
  CHECK(s.final_time.lo > 0.0);
  // The same aircraft, bounds and QP settings as the geometric problem it is compared with.
  const json geometric = spec_test::paper_spec_json();
  const json ocp = trajgen::ocp_spec_to_json(s);
  for (const char* part : {"vehicle", "state_bounds", "control_bounds", "obstacle_capacity", "obstacle_slots",
                           "clearance", "standoff", "turn_margin", "qp"}) {
    INFO(part);
    CHECK(ocp.at(part) == geometric.at(part));
  }
  // The struct's initial values are the file's numbers.
  trajgen::OcpSpec defaults;
  defaults.name = "ocp_n30";
  CHECK(trajgen::ocp_spec_to_json(defaults) == ocp);
  CHECK_NOTHROW(trajgen::validate_ocp_spec(defaults));
}

TEST_CASE("ocp spec round trip: JSON -> struct -> JSON is the identity", "[spec][ocp]") {
  const json j = ocp_json();
  CHECK(trajgen::ocp_spec_to_json(trajgen::parse_ocp_spec(j)) == j);
}

TEST_CASE("the kinds: absent or geometric, ocp_lgl, and nothing else", "[spec][ocp]") {
  const json geometric = spec_test::paper_spec_json();
  const json ocp = ocp_json();
  CHECK(trajgen::spec_kind(geometric) == trajgen::SpecKind::geometric);
  CHECK(trajgen::spec_kind(ocp) == trajgen::SpecKind::ocp_lgl);
  CHECK(trajgen::load_spec_kind(spec_test::source_path("problems/ocp_n30.json")) == trajgen::SpecKind::ocp_lgl);
  CHECK(trajgen::load_spec_kind(spec_test::source_path("problems/ascent_n5.json")) == trajgen::SpecKind::geometric);
  // "kind": "geometric" may be written; it changes nothing.
  json explicit_geometric = geometric;
  explicit_geometric["kind"] = "geometric";
  CHECK(trajgen::spec_to_json(trajgen::parse_spec(explicit_geometric)) == geometric);
  // A geometric command given an OCP spec says so, naming the kind, before any other field.
  const std::string refused = spec_test::spec_error(ocp);
  CHECK(starts_with(refused, "kind: \"ocp_lgl\" is an optimal-control spec"));
  CHECK(refused.find("not implemented yet") != std::string::npos);
  const std::string from_file = error_of([] { trajgen::load_spec(spec_test::source_path("problems/ocp_n30.json")); });
  CHECK(from_file.find("ocp_n30.json: kind: \"ocp_lgl\"") != std::string::npos);
  // And the OCP parser given a geometric spec.
  CHECK(starts_with(ocp_error(geometric), "kind: missing (required field"));
  CHECK(starts_with(ocp_error(explicit_geometric), "kind: must be \"ocp_lgl\""));
  // Unknown kinds and wrong types, from both parsers.
  for (const json& k : {json("ocp"), json("OCP_LGL"), json("")}) {
    json bad = ocp;
    bad["kind"] = k;
    INFO(k.dump());
    CHECK(starts_with(ocp_error(bad), "kind: unknown spec kind"));
    CHECK(starts_with(spec_test::spec_error(bad), "kind: unknown spec kind"));
  }
  for (const json& k : {json(1), json(true), json::array(), json(nullptr)}) {
    json bad = ocp;
    bad["kind"] = k;
    INFO(k.dump());
    CHECK(starts_with(ocp_error(bad), "kind: must be a string"));
    json bad_geometric = geometric;
    bad_geometric["kind"] = k;
    CHECK(starts_with(spec_test::spec_error(bad_geometric), "kind: must be a string"));
  }
}

TEST_CASE("ocp spec: every missing field is named", "[spec][ocp]") {
  const json good = ocp_json();
  REQUIRE(ocp_error(good).empty());
  for (const auto& leaf : spec_test::leaves_of(good)) {
    json bad = good;
    bad[leaf.parent_pointer()].erase(leaf.back());
    const std::string message = ocp_error(bad);
    INFO(leaf.to_string() << " -> " << message);
    CHECK(starts_with(message, dotted(leaf) + ": missing (required field"));
  }
  for (const char* object : {"final_time", "vehicle", "state_bounds", "control_bounds", "weights", "qp", "scp"}) {
    json bad = good;
    bad.erase(object);
    CHECK(ocp_error(bad) == std::string(object) + ": missing (required field)");
  }
}

TEST_CASE("ocp spec: an unknown field is refused in every object, with a hint for near misses", "[spec][ocp]") {
  const json good = ocp_json();
  for (const auto& object : spec_test::objects_of(good)) {
    json bad = good;
    bad[object]["zzz_unknown"] = 1;
    const std::string message = ocp_error(bad);
    INFO(object.to_string() << " -> " << message);
    CHECK(message == dotted(object / "zzz_unknown") + ": unknown field");
  }
  json typo = good;
  typo["node"] = typo["nodes"];
  typo.erase("nodes");
  CHECK(ocp_error(typo) == "node: unknown field (did you mean \"nodes\"?)");
  // The geometric spec's fields are not this kind's.
  json geometric_field = good;
  geometric_field["weights"]["kappa"] = 0.7;
  CHECK(starts_with(ocp_error(geometric_field), "weights.kappa: unknown field"));
}

TEST_CASE("ocp spec: every field of the wrong type, and every NaN or Inf, is named", "[spec][ocp]") {
  const json good = ocp_json();
  for (const auto& leaf : spec_test::leaves_of(good)) {
    for (const json& wrong : {json("nan"), json(true), json::array(), json(nullptr)}) {
      if (good[leaf].is_string() && wrong.is_string()) continue;
      json bad = good;
      bad[leaf] = wrong;
      const std::string message = ocp_error(bad);
      INFO(leaf.to_string() << " = " << wrong.dump() << " -> " << message);
      CHECK(starts_with(message, dotted(leaf) + ": must be "));
    }
    if (good[leaf].is_number_float() || (good[leaf].is_number() && !good[leaf].is_number_integer())) {
      for (double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        json bad = good;
        bad[leaf] = v;
        const std::string message = ocp_error(bad);
        INFO(leaf.to_string() << " = " << v << " -> " << message);
        CHECK(starts_with(message, dotted(leaf) + ": must be finite"));
      }
    }
  }
  json fraction = good;
  fraction["nodes"] = 30.0;
  CHECK(ocp_error(fraction) == "nodes: must be an integer, not a number");
}

TEST_CASE("ocp spec: values out of range are refused, naming the field", "[spec][ocp]") {
  const json good = ocp_json();
  struct Case {
    const char* pointer;
    json value;
    const char* prefix;
  };
  const Case cases[] = {
      {"/name", "9lives", "name: must be a C identifier"},
      {"/name", "int", "name: must be a C identifier"},
      {"/nodes", 1, "nodes: must be an integer from 2 to 100"},
      {"/nodes", 101, "nodes: must be an integer from 2 to 100"},
      {"/obstacle_capacity", -1, "obstacle_capacity: must be an integer from 0 to 1000"},
      {"/obstacle_slots", 0, "obstacle_slots: must be an integer from 1 to 20"},
      {"/obstacle_slots", 21, "obstacle_slots: must be an integer from 1 to 20"},
      {"/final_time/lo", 0, "final_time.lo: must be > 0"},
      {"/final_time/lo", -5, "final_time.lo: must be > 0"},
      {"/final_time/lo", 60, "final_time: lo (60) must be < hi (60)"},
      {"/final_time/hi", 1e6, "final_time.hi: must be within [0, 100000]"},
      {"/vehicle/mass", 0, "vehicle.mass: must be > 0"},
      {"/vehicle/oswald_efficiency", 1.5, "vehicle.oswald_efficiency: must be within [0, 1]"},
      {"/state_bounds/v/lo", 0, "state_bounds.v.lo: must be > 0"},
      {"/state_bounds/gamma/hi", 1.6, "state_bounds.gamma.hi"},
      {"/state_bounds/x/hi", -2, "state_bounds.x: lo (-1) must be < hi (-2)"},
      {"/control_bounds/alpha/lo", 0.1, "control_bounds.alpha.lo: must be 0"},
      {"/control_bounds/bank/lo", -0.5, "control_bounds.bank: must be symmetric"},
      {"/control_bounds/thrust/lo", 1, "control_bounds.thrust.lo: must be 0"},
      {"/weights/beta", -1, "weights.beta: must be >= 0"},
      {"/weights/eta", -0.1, "weights.eta: must be >= 0"},
      {"/weights/robustness", -2, "weights.robustness: must be >= 0"},
      {"/clearance", 0, "clearance: must be > 0"},
      {"/standoff", 101, "standoff: must be within [0, 100]"},
      {"/turn_margin", 0, "turn_margin: must be > 0"},
      {"/turn_margin", 0.6, "turn_margin: must be < 0.578"},
      {"/qp/max_iterations", 0, "qp.max_iterations: must be an integer from 1 to 1000"},
      {"/qp/tolerance", 0.1, "qp.tolerance: must be within"},
      {"/scp/max_iterations", 1001, "scp.max_iterations: must be an integer from 1 to 1000"},
      {"/scp/trust_radius", 0, "scp.trust_radius: must be > 0"},
      {"/scp/penalty", 1e13, "scp.penalty: must be within"},
      {"/scp/tolerance", 1e-5, "scp.tolerance: must be within"},
      {"/scp/defect_tolerance", 1e-2, "scp.defect_tolerance: must be within [1e-14, 0.001]"},
      {"/scp/defect_tolerance", 0, "scp.defect_tolerance: must be within"},
  };
  for (const Case& c : cases) {
    json bad = good;
    bad[json::json_pointer(c.pointer)] = c.value;
    const std::string message = ocp_error(bad);
    INFO(c.pointer << " = " << c.value.dump() << " -> " << message);
    CHECK(starts_with(message, c.prefix));
  }
  // No obstacles need no slot.
  json none = good;
  none["obstacle_capacity"] = 0;
  none["obstacle_slots"] = 0;
  CHECK(ocp_error(none).empty());
  // The same checks on a struct built in C++.
  trajgen::OcpSpec s;
  s.name = "x";
  s.final_time = {5.0, 2.0};
  CHECK(error_of([&] { trajgen::validate_ocp_spec(s); }) == "final_time: lo (5) must be < hi (2)");
  s.final_time = {1.0, 2.0};
  s.scp.defect_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK(error_of([&] { trajgen::validate_ocp_spec(s); }) == "scp.defect_tolerance: must be finite (got nan)");
}
