// `trajgen check` through run_check_command: exit codes and the JSON report.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_verify_helpers.hpp"
#include "cli/commands.hpp"

using namespace trajgen;

namespace {

struct Files {
  std::filesystem::path dir, spec, scenario, trajectory;
  Files(const Spec& s, const Scenario& sc, const Trajectory& tr) {
    dir = std::filesystem::temp_directory_path() / "trajgen_verify_check_test";
    std::filesystem::create_directories(dir);
    spec = dir / "spec.json";
    scenario = dir / "scenario.json";
    trajectory = dir / "trajectory.json";
    std::ofstream(spec) << spec_to_json(s).dump(2);
    std::ofstream(scenario) << scenario_to_json(sc).dump(2);
    std::ofstream(trajectory) << trajectory_to_json(tr).dump(2);
  }
  ~Files() { std::filesystem::remove_all(dir); }
};

int run(const std::vector<std::string>& args, std::string& out, std::string& err) {
  std::ostringstream o, e;
  const int rc = run_check_command(args, o, e);
  out = o.str();
  err = e.str();
  return rc;
}

}  // namespace

TEST_CASE("check: 0 for feasible, 1 for infeasible, 2 for bad input", "[verify][cli]") {
  Spec spec;
  spec.name = "check_test";
  Scenario sc;
  Obstacle o;
  o.center = {50, 30, 10};
  o.semi_axes = {8, 8, 8};
  o.exponents = {2, 2, 2};
  sc.obstacles.push_back(o);
  Trajectory tr = verify_test::straight_line(spec, sc, 8.5);
  std::string out, err;
  {
    Files f(spec, sc, tr);
    CHECK(run({f.spec.string(), f.scenario.string(), f.trajectory.string()}, out, err) == 0);
    CHECK(out.find("verdict: FEASIBLE") != std::string::npos);
    const auto plot = f.dir / "p.svg";
    CHECK(run({f.spec.string(), f.scenario.string(), f.trajectory.string(), "--json", "--plot", plot.string()},
              out, err) == 0);
    const auto j = nlohmann::json::parse(out);  // exactly one JSON object
    CHECK(j.at("verdict") == "feasible");
    CHECK(j.at("checks").at("clearance").at("evaluated") == spec.points);
    CHECK(std::filesystem::exists(plot));

    CHECK(run({f.spec.string(), f.scenario.string()}, out, err) == 2);
    CHECK(err.find("usage") != std::string::npos);
    CHECK(run({f.spec.string(), f.scenario.string(), f.trajectory.string(), "--bogus"}, out, err) == 2);
    CHECK(run({f.spec.string(), f.scenario.string(), (f.dir / "missing.json").string()}, out, err) == 2);
    CHECK(err.find("missing.json") != std::string::npos);
    CHECK(err.find('\n') == err.size() - 1);  // one line
  }
  tr.points[7].y += 0.5;
  {
    Files f(spec, sc, tr);
    CHECK(run({f.spec.string(), f.scenario.string(), f.trajectory.string()}, out, err) == 1);
    CHECK(out.find("verdict: INFEASIBLE") != std::string::npos);
    CHECK(out.find("spacing") != std::string::npos);
    CHECK(run({f.spec.string(), f.scenario.string(), f.trajectory.string(), "--json"}, out, err) == 1);
    const auto j = nlohmann::json::parse(out);
    CHECK(j.at("feasible") == false);
    CHECK(j.at("violations").size() > 0);
  }
}
