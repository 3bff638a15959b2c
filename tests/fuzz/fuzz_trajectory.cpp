// Trajectory reader: text -> parse_json_text -> parse_trajectory. Accepted
// trajectories round-trip through trajectory_to_json (NaN is written as
// null and read back as NaN, so the second write equals the first).
#include <cstdint>
#include "fuzz_common.hpp"
#include "spec/json_file.hpp"
#include "spec/trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::text_of(data, size);
  nlohmann::json j;
  if (!fuzz::accepted("parse_json_text", [&] { j = trajgen::parse_json_text(text, "fuzz"); })) return 0;
  trajgen::Trajectory t;
  if (!fuzz::accepted("parse_trajectory", [&] { t = trajgen::parse_trajectory(j); })) return 0;
  const nlohmann::json w1 = trajgen::trajectory_to_json(t);
  trajgen::Trajectory t2;
  if (!fuzz::accepted("parse_trajectory(trajectory_to_json)", [&] { t2 = trajgen::parse_trajectory(w1); }))
    fuzz::fail("parse_trajectory refuses what trajectory_to_json wrote: " + w1.dump());
  fuzz::require_same(w1, trajgen::trajectory_to_json(t2), "trajectory");
  return 0;
}
