// QP JSON reader: text -> parse_json_text -> qp_from_json. Accepted
// instances round-trip through qp_to_json.
#include <cstdint>
#include "fuzz_common.hpp"
#include "qp/qp_json.hpp"
#include "spec/json_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::text_of(data, size);
  nlohmann::json j;
  if (!fuzz::accepted("parse_json_text", [&] { j = trajgen::parse_json_text(text, "fuzz"); })) return 0;
  trajgen::QpInstance qp;
  if (!fuzz::accepted("qp_from_json", [&] { qp = trajgen::qp_from_json(j); })) return 0;
  const nlohmann::json w1 = trajgen::qp_to_json(qp);
  trajgen::QpInstance qp2;
  if (!fuzz::accepted("qp_from_json(qp_to_json)", [&] { qp2 = trajgen::qp_from_json(w1); }))
    fuzz::fail("qp_from_json refuses what qp_to_json wrote: " + w1.dump());
  fuzz::require_same(w1, trajgen::qp_to_json(qp2), "qp json");
  return 0;
}
