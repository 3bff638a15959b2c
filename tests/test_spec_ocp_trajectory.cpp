// The OCP trajectory file (spec/ocp_trajectory.hpp): every field validated,
// the first bad one named with the reason; the row count is the spec's N + 1.
#include <catch2/catch.hpp>
#include <string>

#include "spec/ocp_trajectory.hpp"
#include "test_spec_helpers.hpp"

using nlohmann::json;
using spec_test::error_of;
using trajgen::OcpTrajectory;

namespace {

constexpr int kN = 4;

json sample() {
  json points = json::array();
  for (int i = 0; i <= kN; ++i)
    points.push_back({{"t", 1.0 * i}, {"x", 10.0 * i}, {"y", 0.5}, {"z", 10}, {"v", 8}, {"gamma", 0.01},
                      {"psi", -0.2}, {"a", 0.1}, {"omega_gamma", 0}, {"omega_psi", 0.05}, {"thrust", 0.4},
                      {"bank", 0.02}, {"alpha", 0.15}, {"note", "extra fields are ignored"}});
  return {{"kind", "ocp_lgl"}, {"approach", "ocp_warm"}, {"status", "feasible"}, {"iterations", 12},
          {"qp_iterations", 180}, {"solve_time_s", 0.0123}, {"final_time", 12.5}, {"cost", 456.7},
          {"cost_eq3", 456.7}, {"defect_max", 3e-9}, {"points", points}, {"solver", "extra too"}};
}

std::string error(const json& j, int n = kN) {
  return error_of([&] { trajgen::parse_ocp_trajectory(j, n); });
}

}  // namespace

TEST_CASE("ocp trajectory: reads every field, ignores extra ones, writes back the same", "[spec][ocp]") {
  const OcpTrajectory t = trajgen::parse_ocp_trajectory(sample(), kN);
  CHECK(t.approach == "ocp_warm");
  CHECK(t.status == "feasible");
  CHECK(t.iterations == 12);
  CHECK(t.qp_iterations == 180);
  CHECK(t.solve_time_s == 0.0123);
  CHECK(t.final_time == 12.5);
  CHECK(t.cost_eq3 == 456.7);
  CHECK(t.defect_max == 3e-9);
  REQUIRE(t.nodes.size() == kN + 1);
  CHECK(t.nodes[3].x == 30);
  CHECK(t.nodes[3].psi == -0.2);
  CHECK(t.nodes[3].omega_psi == 0.05);
  CHECK(t.nodes[3].alpha == 0.15);
  const OcpTrajectory back = trajgen::parse_ocp_trajectory(trajgen::ocp_trajectory_to_json(t), kN);
  CHECK(trajgen::ocp_trajectory_to_json(back) == trajgen::ocp_trajectory_to_json(t));
  // Claimed figures may be null (non-finite).
  json j = sample();
  j["cost"] = nullptr;
  j["defect_max"] = nullptr;
  CHECK(error(j).empty());
}

TEST_CASE("ocp trajectory: each missing field is named", "[spec][ocp]") {
  for (const char* key : {"kind", "approach", "status", "iterations", "qp_iterations", "solve_time_s", "final_time",
                          "cost", "cost_eq3", "defect_max", "points"}) {
    json j = sample();
    j.erase(key);
    CHECK(error(j) == std::string(key) + ": missing (required field)");
  }
  for (const char* key : {"t", "x", "y", "z", "v", "gamma", "psi", "a", "omega_gamma", "omega_psi", "thrust", "bank",
                          "alpha"}) {
    json j = sample();
    j["points"][2].erase(key);
    CHECK(error(j) == std::string("points[2].") + key + ": missing (required field)");
  }
}

TEST_CASE("ocp trajectory: wrong count, NaN (null), wrong types and values, named with the reason", "[spec][ocp]") {
  CHECK(error(sample(), 30) ==
        "points: 5 rows, but the spec's N = 30 has 31 LGL nodes (one row per node, node 0 the start)");
  json j = sample();
  j["points"][3]["v"] = nullptr;  // how nlohmann writes a NaN
  CHECK(error(j) == "points[3].v: must be a finite number, not null (a NaN or Inf was written)");
  j = sample();
  j["points"][1]["gamma"] = "0.1";
  CHECK(error(j) == "points[1].gamma: must be a number, not a string");
  j = sample();
  j["final_time"] = nullptr;
  CHECK(error(j).rfind("final_time: must be a finite number, not null", 0) == 0);
  j["final_time"] = -1;
  CHECK(error(j) == "final_time: -1 must be positive");
  j = sample();
  j["kind"] = "geometric";
  CHECK(error(j).rfind("kind: \"geometric\", but an OCP trajectory says \"ocp_lgl\"", 0) == 0);
  j = sample();
  j["approach"] = "geometric";
  CHECK(error(j) == "approach: \"geometric\" is not one of ocp_cold, ocp_warm, ipopt_cold, ipopt_warm");
  j = sample();
  j["iterations"] = 2.5;
  CHECK(error(j) == "iterations: must be a non-negative integer, not 2.5");
  j = sample();
  j["qp_iterations"] = -1;
  CHECK(error(j) == "qp_iterations: must be a non-negative integer, not -1");
  j = sample();
  j["status"] = 1;
  CHECK(error(j) == "status: must be a string, not an integer");
  j = sample();
  j["points"] = json::object();
  CHECK(error(j) == "points: must be an array, not an object");
  j = sample();
  j["points"][0] = 3;
  CHECK(error(j) == "points[0]: must be an object, not an integer");
  j = sample();
  j["defect_max"] = -1e-9;
  CHECK(error(j).rfind("defect_max: -1e-09 is negative", 0) == 0);
  CHECK(error(json::array()) == "(top level): must be an object, not an array");
}
