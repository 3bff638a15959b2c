// The JSON Schemas in problems/schema/ agree with the validator: the same
// fields, the same required ones, and every bound the schema states is
// refused by the validator too (the validator checks more: docs/spec.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "spec/ocp_spec.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::dotted;
using spec_test::starts_with;

namespace {

std::set<std::string> keys_of(const json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

std::set<std::string> strings_of(const json& array) { return {array.begin(), array.end()}; }

// Walks the instance and the schema together; optional lists the field names
// that may be left out.
void compare_structure(const json& schema, const json& instance, const std::string& path,
                       const std::set<std::string>& optional) {
  INFO(path);
  if (instance.is_object()) {
    REQUIRE(schema.at("type") == "object");
    CHECK(schema.at("additionalProperties") == false);
    // The schema lists what the instance has, plus at most optional fields.
    const std::set<std::string> properties = keys_of(schema.at("properties"));
    for (const auto& name : keys_of(instance)) CHECK(properties.count(name) == 1);
    std::set<std::string> required;
    for (const auto& name : properties)
      if (optional.count(name) == 0) {
        required.insert(name);
        CHECK(instance.contains(name));
      }
    CHECK(strings_of(schema.at("required")) == required);
    for (const auto& item : instance.items())
      compare_structure(schema.at("properties").at(item.key()), item.value(),
                        path.empty() ? item.key() : path + "." + item.key(), optional);
  } else if (instance.is_array()) {
    REQUIRE(schema.at("type") == "array");
    if (schema.contains("minItems")) CHECK(schema.at("minItems") == instance.size());
    for (std::size_t k = 0; k < instance.size(); ++k)
      compare_structure(schema.at("items"), instance[k], path + "[" + std::to_string(k) + "]", optional);
  } else if (instance.is_number_integer()) {
    CHECK(schema.at("type") == "integer");
  } else if (instance.is_number()) {
    CHECK(schema.at("type") == "number");
  } else {
    CHECK(schema.at("type") == "string");
  }
}

// "/a/0/b" -> {"a", "0", "b"} (the keys here hold no '/' or '~').
std::vector<std::string> tokens_of(const json::json_pointer& pointer) {
  std::vector<std::string> tokens;
  const std::string text = pointer.to_string();
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t next = text.find('/', at + 1);
    tokens.push_back(text.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1));
    at = next == std::string::npos ? text.size() : next;
  }
  return tokens;
}

// Values just outside each bound that the schema states for one number.
std::vector<double> outside_values(const json& schema) {
  std::vector<double> out;
  const bool integer = schema.value("type", "") == "integer";
  if (schema.contains("minimum")) {
    const double m = schema["minimum"];
    out.push_back(integer ? m - 1 : std::nextafter(m, -INFINITY));
  }
  if (schema.contains("maximum")) {
    const double m = schema["maximum"];
    out.push_back(integer ? m + 1 : std::nextafter(m, INFINITY));
  }
  if (schema.contains("exclusiveMinimum")) out.push_back(schema["exclusiveMinimum"]);
  if (schema.contains("exclusiveMaximum")) out.push_back(schema["exclusiveMaximum"]);
  if (schema.contains("const")) out.push_back(schema["const"].get<double>() + 0.5);
  return out;
}

// For every number of the instance, each value outside its schema bounds is
// refused by check(), with a message naming that field (or, for an end of
// an interval, the interval).
template <class Check>
void check_bounds(const json& schema, const json& good, Check check) {
  int checked = 0;
  for (const auto& leaf : spec_test::leaves_of(good)) {
    if (!good[leaf].is_number()) continue;
    // The schema node of the leaf: properties/<key> for objects, items for arrays.
    const json* node = &schema;
    for (const std::string& token : tokens_of(leaf))
      node = node->at("type") == "array" ? &node->at("items") : &node->at("properties").at(token);
    for (double value : outside_values(*node)) {
      json bad = good;
      if (good[leaf].is_number_integer()) bad[leaf] = static_cast<long long>(value);
      else bad[leaf] = value;
      const std::string message = check(bad);
      INFO(leaf.to_string() << " = " << value << " -> " << message);
      CHECK((starts_with(message, dotted(leaf) + ":") || starts_with(message, dotted(leaf.parent_pointer()) + ":")));
      ++checked;
    }
  }
  CHECK(checked > 10);
}

}  // namespace

TEST_CASE("the schemas are JSON Schema 2020-12 documents", "[schema]") {
  for (const char* name : {"spec", "ocp_spec", "scenario"}) {
    const json schema = spec_test::read_json(std::string("problems/schema/") + name + ".schema.json");
    CHECK(schema.at("$schema") == "https://json-schema.org/draft/2020-12/schema");
    CHECK(schema.at("type") == "object");
  }
}

TEST_CASE("spec schema: same fields as the validator, all required but kind", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/spec.schema.json");
  compare_structure(schema, trajgen::spec_to_json(spec_test::paper_spec()), "", {"kind"});
  CHECK(schema.at("properties").at("kind").at("const") == "geometric");
}

TEST_CASE("ocp spec schema: same fields as the validator, all required", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/ocp_spec.schema.json");
  const trajgen::OcpSpec s = trajgen::parse_ocp_spec(spec_test::read_json("problems/ocp_n30.json"));
  compare_structure(schema, trajgen::ocp_spec_to_json(s), "", {});
  CHECK(schema.at("properties").at("kind").at("const") == "ocp_lgl");
}

TEST_CASE("ocp spec schema: every bound it states is enforced by the validator", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/ocp_spec.schema.json");
  // Through the struct, so every number is a double (the file writes 0, not 0.0).
  const json good = trajgen::ocp_spec_to_json(trajgen::parse_ocp_spec(spec_test::read_json("problems/ocp_n30.json")));
  check_bounds(schema, good, [](const json& j) {
    return spec_test::error_of([&] { trajgen::parse_ocp_spec(j); });
  });
}

TEST_CASE("scenario schema: same fields as the validator, velocity optional", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/scenario.schema.json");
  const trajgen::Scenario example =
      trajgen::load_scenario(spec_test::source_path("problems/scenarios/example.json"));
  compare_structure(schema, trajgen::scenario_to_json(example), "", {"velocity"});
}

TEST_CASE("spec schema: every bound it states is enforced by the validator", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/spec.schema.json");
  check_bounds(schema, trajgen::spec_to_json(spec_test::paper_spec()), spec_test::spec_error);
  // The name pattern.
  json bad = spec_test::paper_spec_json();
  bad["name"] = "9lives";
  CHECK(starts_with(spec_test::spec_error(bad), "name:"));
}

TEST_CASE("scenario schema: every bound it states is enforced by the validator", "[schema]") {
  const json schema = spec_test::read_json("problems/schema/scenario.schema.json");
  const json example = trajgen::scenario_to_json(
      trajgen::load_scenario(spec_test::source_path("problems/scenarios/example.json")));
  check_bounds(schema, example, [](const json& j) { return spec_test::scenario_error(j); });
}
