// QPS reader: text -> read_qps. An accepted file gives an instance that
// qp_to_json writes and qp_from_json accepts back unchanged (the QPS reader
// has no writer of its own; QP JSON is the exchange format).
#include <cstdint>
#include <sstream>
#include "fuzz_common.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::text_of(data, size));
  trajgen::QpInstance qp;
  if (!fuzz::accepted("read_qps", [&] { qp = trajgen::read_qps(in, "fuzz.qps"); })) return 0;
  const nlohmann::json w1 = trajgen::qp_to_json(qp);
  trajgen::QpInstance qp2;
  if (!fuzz::accepted("qp_from_json(qp_to_json(read_qps))", [&] { qp2 = trajgen::qp_from_json(w1); }))
    fuzz::fail("qp_from_json refuses the instance read_qps built: " + w1.dump().substr(0, 2000));
  fuzz::require_same(w1, trajgen::qp_to_json(qp2), "qps -> qp json");
  return 0;
}
