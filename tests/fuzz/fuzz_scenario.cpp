// Scenario reader: text -> parse_json_text -> parse_scenario, without a spec
// and against problems/<TG_FUZZ_SPEC>.json. Accepted scenarios round-trip
// through scenario_to_json and pass validate_scenario.
#include <cstdint>
#include "fuzz_common.hpp"
#include "spec/json_file.hpp"
#include "spec/scenario.hpp"

namespace {
const trajgen::Spec& the_spec() {
  static const trajgen::Spec s = trajgen::load_spec(TG_FUZZ_SPEC_PATH);
  return s;
}

void check(const nlohmann::json& j, const trajgen::Spec* spec) {
  trajgen::Scenario s;
  if (!fuzz::accepted("parse_scenario", [&] { s = trajgen::parse_scenario(j, spec); })) return;
  if (!fuzz::accepted("validate_scenario", [&] { trajgen::validate_scenario(s, spec); }))
    fuzz::fail("parse_scenario accepted a scenario that validate_scenario refuses: " + j.dump());
  const nlohmann::json w1 = trajgen::scenario_to_json(s);
  trajgen::Scenario s2;
  if (!fuzz::accepted("parse_scenario(scenario_to_json)", [&] { s2 = trajgen::parse_scenario(w1, spec); }))
    fuzz::fail("parse_scenario refuses what scenario_to_json wrote: " + w1.dump());
  fuzz::require_same(w1, trajgen::scenario_to_json(s2), "scenario");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::text_of(data, size);
  nlohmann::json j;
  if (!fuzz::accepted("parse_json_text", [&] { j = trajgen::parse_json_text(text, "fuzz"); })) return 0;
  check(j, nullptr);
  check(j, &the_spec());
  return 0;
}
