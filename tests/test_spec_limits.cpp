// Limits on JSON input (docs/spec.md, "Input limits"): time linear in the
// input, a size cap checked before reading, a depth cap, and messages a
// person can act on (full path of a duplicate key, hostile keys escaped and
// cut, a directory named as one).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "spec/json_file.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::error_of;
using spec_test::starts_with;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.flush());
}

std::string parse_error(const std::string& text) {
  return error_of([&] { trajgen::parse_json_text(text, "f.json"); });
}

}  // namespace

TEST_CASE("a scenario with 200k obstacles is refused for their number, in linear time", "[limits]") {
  // The example's start, goal and reference, then 200000 small obstacles
  // (11.8 MB, under the size cap). nlohmann's callback parser took 33 s.
  std::string text = R"({"start":{"x":0,"y":0,"z":10,"v":8,"gamma":0,"psi":0},"goal":{"x":100,"y":0,"z":10},)"
                     R"("reference":{"y":0,"z":10},"obstacles":[)";
  for (int k = 0; k < 200000; ++k)
    text += std::string(k ? "," : "") + R"({"center":[5,1,1],"semi_axes":[1,1,1],"exponents":[2,2,2]})";
  text += "]}";
  REQUIRE(text.size() < trajgen::kMaxJsonFileBytes);
  const std::string directory = spec_test::fresh_directory();
  const std::string path = directory + "/many.json";
  write_text(path, text);
  // CPU time, so a loaded machine does not make the test flaky.
  const std::clock_t start = std::clock();
  const std::string message = error_of([&] { trajgen::load_scenario(path); });
  const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  CHECK(message == path + ": obstacles: 200000 obstacles, more than the limit of 1000");
  CHECK(seconds < 5.0);
  std::filesystem::remove_all(directory);
}

TEST_CASE("a duplicate key is reported with its full path from the root", "[limits]") {
  CHECK(parse_error(R"({"obstacles": [{}, {}, {}, {"center": [1, 2, 3], "velocity": {"speed": 1, "speed": 2}}]})") ==
        "f.json: obstacles[3].velocity.speed: duplicate key \"speed\"");
  CHECK(parse_error(R"({"a": 1, "a": 2})") == "f.json: a: duplicate key \"a\"");
  CHECK(parse_error(R"([[1], [{"k": 1, "k": 2}]])") == "f.json: [1][0].k: duplicate key \"k\"");
  // Later siblings are not confused with the duplicate's own object.
  CHECK(parse_error(R"({"a": {"x": 1}, "b": [{"x": 1}, {"x": 1, "y": {"z": 0}, "x": 2}]})") ==
        "f.json: b[1].x: duplicate key \"x\"");
  // The same key in different objects is fine, and the value is the DOM
  // nlohmann itself builds.
  const char* fine = R"({"a": {"lo": 1}, "b": {"lo": [2, {"lo": null}]}, "c": [true, -3, 1.5, "s"]})";
  CHECK(trajgen::parse_json_text(fine, "f") == json::parse(fine));
}

TEST_CASE("nesting deeper than the limit is refused", "[limits]") {
  const std::size_t depth = trajgen::kMaxJsonDepth;
  CHECK(parse_error(std::string(depth, '[') + std::string(depth, ']')).empty());
  const std::string message = parse_error(std::string(depth + 1, '[') + std::string(depth + 1, ']'));
  CHECK(starts_with(message, "f.json: [0]"));
  CHECK(message.find("nested more than 64 levels deep") != std::string::npos);
}

TEST_CASE("a file over the size limit is refused with its size and the limit", "[limits]") {
  const std::string directory = spec_test::fresh_directory();
  const std::string path = directory + "/big.json";
  // Valid JSON, so only the size can refuse it.
  write_text(path, "{}" + std::string(trajgen::kMaxJsonFileBytes - 1, ' '));
  CHECK(error_of([&] { trajgen::read_json_file(path); }) ==
        path + ": 16777217 bytes, more than the input limit of 16777216 bytes (16 MiB)");
  write_text(path, "{}" + std::string(trajgen::kMaxJsonFileBytes - 2, ' '));
  CHECK(error_of([&] { trajgen::read_json_file(path); }).empty());
  std::filesystem::remove_all(directory);
}

TEST_CASE("a directory given as a JSON input is named as one", "[limits]") {
  const std::string directory = spec_test::fresh_directory();
  CHECK(error_of([&] { trajgen::load_spec(directory); }) == directory + ": is a directory, not a JSON file");
  CHECK(error_of([&] { trajgen::load_scenario(directory); }) == directory + ": is a directory, not a JSON file");
  CHECK(error_of([&] { trajgen::load_trajectory(directory); }) == directory + ": is a directory, not a JSON file");
  std::filesystem::remove_all(directory);
}

TEST_CASE("keys with control characters or of great length are escaped and cut in messages", "[limits]") {
  json scenario = spec_test::read_json("problems/scenarios/example.json");
  // 3 + 1 + 3 + 1 characters, then x's: the cut falls after 52 of them.
  const std::string hostile = std::string("bad\nkey", 7) + std::string(1, '\0') + std::string(1000000, 'x');
  scenario[hostile] = 1;
  CHECK(spec_test::scenario_error(scenario) ==
        "bad\\nkey\\u0000" + std::string(52, 'x') + "\xE2\x80\xA6(1000008 bytes): unknown field");
  // Nested, short and with a backslash: escaped, not cut.
  scenario.erase(hostile);
  scenario["goal"]["a\\b\tc"] = 1;
  CHECK(spec_test::scenario_error(scenario) == "goal.a\\\\b\\tc: unknown field");
  // Cut between characters, never inside one (here 2-byte UTF-8).
  std::string accents;
  for (int k = 0; k < 100; ++k) accents += "\xC3\xA9";
  scenario["goal"].erase("a\\b\tc");
  scenario["goal"][accents] = 1;
  CHECK(spec_test::scenario_error(scenario) ==
        "goal." + accents.substr(0, 120) + "\xE2\x80\xA6(200 bytes): unknown field");
  // A duplicate key is shown the same way.
  CHECK(parse_error("{\"a\\n\": 1, \"a\\n\": 2}") == "f.json: a\\n: duplicate key \"a\\n\"");
}
