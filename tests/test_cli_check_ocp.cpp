// `trajgen check OCP_SPEC SCENARIO TRAJ` through the binary: the dispatch on
// the spec's kind, exit codes 0 / 1 / 2, the JSON report's shape, the plot.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <nlohmann/json.hpp>

#include "test_cli_support.hpp"
#include "test_verify_ocp_helpers.hpp"

namespace fs = std::filesystem;
using namespace trajgen;
using cli_test::Run;

namespace {

const std::string kOcpSpec = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";

struct Case {
  fs::path dir, scenario, trajectory;
  Case(const std::string& name, const Scenario& sc, const OcpTrajectory& tr)
      : dir(cli_test::scratch_dir("check_ocp", name)), scenario(dir / "scenario.json"), trajectory(dir / "traj.json") {
    cli_test::spit(scenario, scenario_to_json(sc).dump(2));
    cli_test::spit(trajectory, ocp_trajectory_to_json(tr).dump(2));
  }
  ~Case() { fs::remove_all(dir); }
  Run check(const std::string& options = "") const {
    return cli_test::trajgen("check " + kOcpSpec + " " + scenario.string() + " " + trajectory.string() + " " + options);
  }
};

}  // namespace

TEST_CASE("check OCP_SPEC: a feasible straight flight exits 0, with the report's JSON shape and a plot",
          "[cli][ocp]") {
  const Scenario sc;
  const Case c("feasible", sc, ocp_test::straight_level(ocp_test::spec_with(30), sc));
  const Run text = c.check();
  INFO(text.output);
  CHECK(text.exit_code == 0);
  CHECK(text.output.find("OCP trajectory (ocp_cold): N = 30 (31 LGL nodes)") != std::string::npos);
  CHECK(text.output.find("verdict: FEASIBLE") != std::string::npos);
  CHECK(text.output.find("from Eq. 9 at each instant on the collocation polynomial") != std::string::npos);
  const Run js = c.check("--json --plot " + (c.dir / "p.svg").string());
  REQUIRE(js.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(js.output);
  CHECK(j["verdict"] == "feasible");
  CHECK(j["feasible"] == true);
  CHECK(j["claimed_status"] == "feasible");
  for (const char* key : {"checks", "violations", "notes", "flown", "flyability", "recomputed_cost_eq3", "defect_max"})
    CHECK(j.contains(key));
  CHECK(j["checks"]["defects"]["evaluated"] == 186);
  CHECK(j["checks"]["defects"]["violated"] == 0);
  CHECK(j["defect_max"].get<double>() < 1e-11);
  CHECK(j["flyability"]["mean_deviation"].get<double>() < 1e-6);
  CHECK(j["flown"]["computed"] == true);
  CHECK(j["flown"]["controls"] == "Eq. 9 on the collocation polynomial");
  const std::string svg = cli_test::slurp(c.dir / "p.svg");
  CHECK(svg.find("class=\"trajectory\"") != std::string::npos);
  CHECK(svg.find("class=\"flown\"") != std::string::npos);
  CHECK(svg.find("LGL nodes") != std::string::npos);
}

TEST_CASE("check OCP_SPEC: a refuted claim exits 1 naming the check", "[cli][ocp]") {
  Scenario sc;
  const OcpTrajectory tr = ocp_test::straight_level(ocp_test::spec_with(30), sc);
  Obstacle o;
  o.center = {50, 1, 10};
  o.semi_axes = {5, 5, 5};
  o.exponents = {2, 2, 2};
  sc.obstacles.push_back(o);
  const Case c("refuted", sc, tr);
  const Run r = c.check("--json");
  INFO(r.output);
  CHECK(r.exit_code == 1);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["verdict"] == "refuted");
  CHECK(j["checks"]["clearance"]["violated"].get<int>() >= 1);
  CHECK(j["violations"][0]["check"] == "clearance");
  CHECK(c.check().output.find("verdict: REFUTED") != std::string::npos);
}

TEST_CASE("check OCP_SPEC: bad files exit 2 naming the field, and write no plot", "[cli][ocp]") {
  const Scenario sc;
  const OcpTrajectory good = ocp_test::straight_level(ocp_test::spec_with(30), sc);
  const Case c("bad", sc, good);
  nlohmann::json j = ocp_trajectory_to_json(good);
  j.erase("final_time");
  cli_test::spit(c.trajectory, j.dump());
  Run r = c.check("--plot " + (c.dir / "p.svg").string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("traj.json: final_time: missing (required field)") != std::string::npos);
  CHECK_FALSE(fs::exists(c.dir / "p.svg"));
  j = ocp_trajectory_to_json(good);
  j["points"].erase(j["points"].begin());
  cli_test::spit(c.trajectory, j.dump());
  r = c.check();
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("points: 30 rows, but the spec's N = 30 has 31 LGL nodes") != std::string::npos);
  j = ocp_trajectory_to_json(good);
  j["points"][5]["psi"] = nullptr;
  cli_test::spit(c.trajectory, j.dump());
  r = c.check();
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("points[5].psi: must be a finite number, not null") != std::string::npos);
  // A geometric trajectory given to an OCP spec.
  cli_test::spit(c.trajectory, R"({"status": "feasible", "points": []})");
  r = c.check();
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("kind: missing") != std::string::npos);
  // The scenario is checked against the OCP spec's bounds.
  Scenario outside;
  outside.xg = 200;
  cli_test::spit(c.scenario, scenario_to_json(outside).dump());
  cli_test::spit(c.trajectory, ocp_trajectory_to_json(good).dump());
  r = c.check();
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("scenario.json: goal.x: 200 is outside the spec's state_bounds.x") != std::string::npos);
}
