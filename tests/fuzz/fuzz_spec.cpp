// Spec reader: text -> parse_json_text (syntax, duplicate keys) -> parse_spec,
// or parse_ocp_spec for "kind": "ocp_lgl". An accepted spec must round-trip
// through its writer, and the struct must pass its validator (the same range
// checks on the C++ side).
#include <cstdint>
#include "fuzz_common.hpp"
#include "spec/json_file.hpp"
#include "spec/ocp_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::text_of(data, size);
  nlohmann::json j;
  if (!fuzz::accepted("parse_json_text", [&] { j = trajgen::parse_json_text(text, "fuzz"); })) return 0;
  trajgen::SpecKind kind = trajgen::SpecKind::geometric;
  if (!fuzz::accepted("spec_kind", [&] { kind = trajgen::spec_kind(j); })) return 0;
  if (kind == trajgen::SpecKind::ocp_lgl) {
    trajgen::OcpSpec o;
    if (!fuzz::accepted("parse_ocp_spec", [&] { o = trajgen::parse_ocp_spec(j); })) return 0;
    if (!fuzz::accepted("validate_ocp_spec", [&] { trajgen::validate_ocp_spec(o); }))
      fuzz::fail("parse_ocp_spec accepted a spec that validate_ocp_spec refuses: " + j.dump());
    const nlohmann::json w = trajgen::ocp_spec_to_json(o);
    trajgen::OcpSpec o2;
    if (!fuzz::accepted("parse_ocp_spec(ocp_spec_to_json)", [&] { o2 = trajgen::parse_ocp_spec(w); }))
      fuzz::fail("parse_ocp_spec refuses what ocp_spec_to_json wrote: " + w.dump());
    fuzz::require_same(w, trajgen::ocp_spec_to_json(o2), "ocp spec");
    if (fuzz::accepted("parse_spec(ocp)", [&] { trajgen::parse_spec(j); }))
      fuzz::fail("parse_spec accepted an ocp_lgl spec: " + j.dump());
    return 0;
  }
  trajgen::Spec s;
  if (!fuzz::accepted("parse_spec", [&] { s = trajgen::parse_spec(j); })) return 0;
  if (!fuzz::accepted("validate_spec", [&] { trajgen::validate_spec(s); }))
    fuzz::fail("parse_spec accepted a spec that validate_spec refuses: " + j.dump());
  const nlohmann::json w1 = trajgen::spec_to_json(s);
  trajgen::Spec s2;
  if (!fuzz::accepted("parse_spec(spec_to_json)", [&] { s2 = trajgen::parse_spec(w1); }))
    fuzz::fail("parse_spec refuses what spec_to_json wrote: " + w1.dump());
  fuzz::require_same(w1, trajgen::spec_to_json(s2), "spec");
  // The text form too (what load_spec reads back from a written file).
  nlohmann::json j3;
  if (!fuzz::accepted("parse_json_text(dump)", [&] { j3 = trajgen::parse_json_text(w1.dump(2), "dump"); }))
    fuzz::fail("parse_json_text refuses spec_to_json's dump");
  fuzz::require_same(w1, j3, "spec text");
  return 0;
}
