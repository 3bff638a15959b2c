// The scenario generators (Monte Carlo, adversarial, hard) draw the same
// scenarios, bit for bit, as before they derived their geometry from the
// spec (issue 10, item 4): for the paper's specs every seeded experiment and
// bench/results/ stays reproducible. The hashes below were computed with the
// generators of commit 51a8489 (the paper's constants written in), over the
// JSON text of every scenario (scenario_to_json(...).dump(), which prints each
// double so that it reads back to the same bits). The adversarial and hard
// hashes were then recomputed once, when Obstacle::velocity and
// clearance_level took the runtime's sin, cos and log (runtime/tg_math.h):
// those generators place moving obstacles at meet - v t, so their centres
// moved in the last bits; with the libm's functions put back, the hashes of
// 51a8489 still matched (checked by hand), so nothing else changed.
#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <string>

#include "spec/hard_scenario.hpp"
#include "spec/scenario.hpp"
#include "test_spec_helpers.hpp"

using namespace trajgen;

namespace {

// FNV-1a, 64 bits, over the scenarios of seeds first..last.
std::uint64_t hash_of(unsigned long long first, unsigned long long last,
                      const std::function<Scenario(unsigned long long)>& draw) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned long long seed = first; seed <= last; ++seed) {
    const std::string text = scenario_to_json(draw(seed)).dump();
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;  // a separator between scenarios
  }
  return h;
}

Spec paper_spec_with(const char* field, const nlohmann::json& value) {
  nlohmann::json j = spec_test::paper_spec_json();
  j[field] = value;
  return parse_spec(j);
}

void check_hash(const char* what, std::uint64_t got, std::uint64_t want) {
  INFO(what << ": got 0x" << std::hex << got);
  CHECK(got == want);
}

}  // namespace

TEST_CASE("generated scenarios for the paper's specs are those of the paper's constants", "[spec][golden]") {
  const Spec n30 = spec_test::paper_spec();
  const Spec n5 = load_spec(spec_test::source_path("problems/ascent_n5.json"));
  const Spec standoff = paper_spec_with("standoff", 0.5);
  const Spec small = paper_spec_with("obstacle_capacity", 10);
  SECTION("Monte Carlo") {
    check_hash("random n30", hash_of(1, 2000, [&](auto s) { return random_scenario_valid(s, n30); }), 0x29f008077e6e98efull);
    check_hash("random n5", hash_of(1, 200, [&](auto s) { return random_scenario_valid(s, n5); }), 0x79cf54dc7e3a1842ull);
    check_hash("random 48301", hash_of(48301, 48301, [&](auto s) { return random_scenario_valid(s, n30); }), 0x1d2c35027c88269full);
    check_hash("random standoff", hash_of(1, 300, [&](auto s) { return random_scenario_valid(s, standoff); }), 0x0d0c3066da75f741ull);
    check_hash("random capacity 10", hash_of(1, 300, [&](auto s) { return random_scenario_valid(s, small); }), 0x730d760aa8c11718ull);
    check_hash("random plain", hash_of(1, 300, [&](auto s) { return random_scenario(s); }), 0x0d0c3066da75f741ull);
  }
  SECTION("adversarial") {
    check_hash("adversarial n30", hash_of(1, 1200, [&](auto s) { return adversarial_scenario_valid(s, n30); }), 0x59dac0d8a8c32f99ull);
    check_hash("adversarial n5", hash_of(1, 120, [&](auto s) { return adversarial_scenario_valid(s, n5); }), 0x6dd8a193e897a98full);
    check_hash("adversarial standoff",
               hash_of(1, 300, [&](auto s) { return adversarial_scenario_valid(s, standoff); }), 0x91ee0cd0b1dfa027ull);
    check_hash("adversarial capacity 10",
               hash_of(1, 300, [&](auto s) { return adversarial_scenario_valid(s, small); }), 0x77be0e38e10f7412ull);
    // the fixture of test_cli_ocp_solve ("... enters a body") is this draw
    const Scenario fixture = load_scenario(spec_test::source_path("tests/scenarios/adversarial_78.json"), &n30);
    CHECK(scenario_to_json(fixture) == scenario_to_json(adversarial_scenario_valid(78, n30)));
  }
  SECTION("hard") {
    check_hash("hard n30", hash_of(1, 300, [&](auto s) { return hard_scenario_valid(s, n30); }), 0x432c595b430529aeull);
    check_hash("hard n5", hash_of(1, 50, [&](auto s) { return hard_scenario_valid(s, n5); }), 0x89e6ec8e722aad60ull);
    check_hash("hard standoff", hash_of(1, 100, [&](auto s) { return hard_scenario_valid(s, standoff); }), 0xecea61dcdce9a99eull);
  }
}
