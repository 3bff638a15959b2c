// The runtime's workspace size is known at compile time: the generator's
// model (TG_RUNTIME_WORKSPACE_BYTES in tg_layout.h, runtime_workspace_bytes in
// report.json) is exactly sizeof the runtime's state on this host, and a
// static buffer sized by the macro is enough for a solve.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "test_runtime_support.hpp"
extern "C" {
#include "tg_layout.h"
}

namespace {
// Sized by the macro alone, as flight code would.
double static_workspace[TG_RUNTIME_WORKSPACE_BYTES / sizeof(double) + 1];
}  // namespace

TEST_CASE("the workspace macro, the report and tg_workspace_size agree", "[runtime]") {
  CHECK(tg_workspace_size() == static_cast<std::size_t>(TG_RUNTIME_WORKSPACE_BYTES));
  std::ifstream in(std::string(TRAJGEN_SOURCE_DIR) + "/generated/ascent_n30/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  CHECK(report.at("runtime_workspace_bytes").get<long long>() == TG_RUNTIME_WORKSPACE_BYTES);
  CHECK(report.at("workspace_bytes").get<long long>() < TG_RUNTIME_WORKSPACE_BYTES);
}

TEST_CASE("a solve in a static buffer sized by the macro", "[runtime]") {
  const trajgen::Spec spec = trajgen::load_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json");
  const trajgen::Scenario s =
      trajgen::load_scenario(std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json", &spec);
  rt_test::CScenario c = rt_test::to_c(s);
  std::vector<tg_point> pts(static_cast<std::size_t>(TG_N + 2));
  tg_solve_info info{};
  const int status = tg_solve_with(static_workspace, TG_RUNTIME_WORKSPACE_BYTES, nullptr, &c.sc, pts.data(), &info,
                                   nullptr, nullptr);
  CHECK(status == TG_STATUS_FEASIBLE);
  // formats.md's claim, at the points (segments: not enforced by the runtime yet).
  CHECK(trajgen::verify_trajectory(spec, s, rt_test::to_trajectory(pts, info)).feasible);
}
