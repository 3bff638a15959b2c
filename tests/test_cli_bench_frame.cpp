// `trajgen bench` on a spec whose bounds are not the paper's (issue 10,
// item 4): v in [15, 25] m/s in a larger, shifted box. Before the scenario
// generators placed the paper's geometry in the spec's bounds, bench refused
// such a spec ("start.v: 8 is outside ..."); now it runs on the Monte Carlo,
// adversarial and hard sets, the C runtime accepts every scenario (none is
// answered bad_input) and no "feasible" claim is refuted. The host's
// validation of the same draws: tests/test_spec_scenario_frame.cpp.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;
using cli_test::Run;

namespace {

// ascent_n10 with x [-20, 600], y [100, 500], z [20, 170], v [15, 25] and
// turn_margin 0.25 (below g cos(gamma_max) / v_hi = 0.277).
const fs::path kFastSpec = fs::path(TRAJGEN_SOURCE_DIR) / "tests/specs/fast_box_n10.json";

nlohmann::json bench(const fs::path& dir, const fs::path& spec, const std::string& options, const std::string& tag) {
  const fs::path out = dir / (tag + ".json");
  const Run r = cli_test::sh("env TRAJGEN_CACHE_DIR=" + (dir / "cache").string() + " " + TRAJGEN_BINARY + " bench " +
                             spec.string() + " " + options + " --json " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);  // 0: no claim refuted
  CHECK(r.output.find("spec fast_box_n10") != std::string::npos);
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("bench runs a spec with other bounds; its scenarios are valid for it", "[cli][bench]") {
  const fs::path dir = cli_test::scratch_dir("cli_bench_frame", "fast");
  const fs::path spec = kFastSpec;
  const nlohmann::json mc = bench(dir, spec, "--count 4 --cost-passes 0", "monte_carlo");
  CHECK(mc.at("count") == 4);
  CHECK(mc.at("refuted") == 0);
  CHECK(mc.at("scenarios").size() == 4u);
  const nlohmann::json adv = bench(dir, spec, "--adversarial --count 6 --cost-passes 0 --max-iterations 10", "adversarial");
  CHECK(adv.at("refuted") == 0);
  const nlohmann::json hard = bench(dir, spec, "--hard --count 2 --cost-passes 0 --max-iterations 10", "hard");
  CHECK(hard.at("refuted") == 0);
  for (const nlohmann::json* set : {&mc, &adv, &hard})
    for (const auto& row : set->at("scenarios")) {
      CHECK(row.at("status") != "bad_input");
      CHECK(row.at("obstacles").get<int>() >= 1);
    }
}
