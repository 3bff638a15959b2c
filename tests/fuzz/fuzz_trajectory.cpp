// Trajectory readers: text -> parse_json_text -> parse_trajectory, and
// parse_ocp_trajectory (N from the row count, so the count rule does not
// refuse everything). Accepted trajectories round-trip through
// trajectory_to_json / ocp_trajectory_to_json (NaN is written as null and
// read back as NaN, so the second write equals the first).
#include <cstdint>
#include "fuzz_common.hpp"
#include "spec/json_file.hpp"
#include "spec/ocp_trajectory.hpp"
#include "spec/trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::text_of(data, size);
  nlohmann::json j;
  if (!fuzz::accepted("parse_json_text", [&] { j = trajgen::parse_json_text(text, "fuzz"); })) return 0;
  if (j.is_object() && j.contains("points") && j["points"].is_array() && !j["points"].empty()) {
    const int n = static_cast<int>(j["points"].size()) - 1;
    trajgen::OcpTrajectory o;
    if (fuzz::accepted("parse_ocp_trajectory", [&] { o = trajgen::parse_ocp_trajectory(j, n); })) {
      const nlohmann::json o1 = trajgen::ocp_trajectory_to_json(o);
      trajgen::OcpTrajectory o2;
      if (!fuzz::accepted("parse_ocp_trajectory(ocp_trajectory_to_json)",
                          [&] { o2 = trajgen::parse_ocp_trajectory(o1, n); }))
        fuzz::fail("parse_ocp_trajectory refuses what ocp_trajectory_to_json wrote: " + o1.dump());
      fuzz::require_same(o1, trajgen::ocp_trajectory_to_json(o2), "ocp trajectory");
    }
  }
  trajgen::Trajectory t;
  if (!fuzz::accepted("parse_trajectory", [&] { t = trajgen::parse_trajectory(j); })) return 0;
  const nlohmann::json w1 = trajgen::trajectory_to_json(t);
  trajgen::Trajectory t2;
  if (!fuzz::accepted("parse_trajectory(trajectory_to_json)", [&] { t2 = trajgen::parse_trajectory(w1); }))
    fuzz::fail("parse_trajectory refuses what trajectory_to_json wrote: " + w1.dump());
  fuzz::require_same(w1, trajgen::trajectory_to_json(t2), "trajectory");
  return 0;
}
