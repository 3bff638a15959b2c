// trajgen_ocp_ipopt and trajgen_scenarios end to end: bad input is refused
// with exit status 2, a reason naming the field or option, and nothing
// written; --eq3-of on a known answer; the scenario files are the bench's
// draws bit for bit.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "spec/hard_scenario.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

const std::string kSource = TRAJGEN_SOURCE_DIR;
const std::string kOcp = kSource + "/problems/ocp_n30.json";
const std::string kGeo = kSource + "/problems/ascent_n30.json";

struct Result {
  int status;
  std::string err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("trajgen_test_ocp_ipopt_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

Result sh(const std::string& binary, const std::string& args) {
  const std::string err = (scratch() / "stderr.txt").string();
  const std::string cmd = "'" + binary + "' " + args + " > /dev/null 2> '" + err + "'";
  const int raw = std::system(cmd.c_str());
  std::ifstream f(err);
  std::stringstream s;
  s << f.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}
Result peer(const std::string& args) { return sh(TRAJGEN_OCP_IPOPT_BINARY, args); }

std::string write(const std::string& name, const nlohmann::json& j) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << j.dump(2) << "\n";
  return p.string();
}

nlohmann::json level_flight_scenario(double z_ref) {
  Scenario s = paper_endpoints();
  s.z_ref = z_ref;
  return scenario_to_json(s);
}

// Straight level flight at 8 m/s from (0, 0, 10) to (100, 0, 10): a geometric
// trajectory file (formats.md) with N + 2 = 32 points.
nlohmann::json level_flight_trajectory() {
  nlohmann::json pts = nlohmann::json::array();
  for (int i = 0; i <= 31; ++i) {
    const double x = 100.0 * i / 31;
    pts.push_back({{"t", x / 8}, {"x", x}, {"y", 0.0}, {"z", 10.0}, {"v", 8.0}, {"gamma", 0.0}, {"psi", 0.0},
                   {"a", 0.0}, {"omega_gamma", 0.0}, {"omega_psi", 0.0}, {"thrust", 0.3}, {"bank", 0.0},
                   {"alpha", 0.05}});
  }
  return {{"status", "feasible"}, {"iterations", 1}, {"solve_time_s", 0.001}, {"cost", 0.0}, {"points", pts}};
}

}  // namespace

TEST_CASE("trajgen_ocp_ipopt refuses bad input with status 2, naming what is wrong, writing nothing",
          "[ocp][ipopt][tool]") {
  const std::string scen = write("level.json", level_flight_scenario(10));
  const std::string geo = write("geo.json", level_flight_trajectory());
  const std::string out = (scratch() / "out.json").string();
  fs::remove(out);
  struct Case {
    std::string args, reason;
  };
  const Case cases[] = {
      {"", "expected OCP_SPEC SCENARIO"},
      {"'" + kOcp + "'", "expected OCP_SPEC SCENARIO"},
      {"'" + kGeo + "' '" + scen + "' -o '" + out + "'", "kind"},
      {"'" + kOcp + "' '" + (scratch() / "absent.json").string() + "' -o '" + out + "'", "absent.json"},
      {"'" + kOcp + "' '" + scen + "' --max-iter abc -o '" + out + "'", "--max-iter"},
      {"'" + kOcp + "' '" + scen + "' --max-time -1 -o '" + out + "'", "--max-time"},
      {"'" + kOcp + "' '" + scen + "' --hessian newton -o '" + out + "'", "--hessian"},
      {"'" + kOcp + "' '" + scen + "' --warm '" + geo + "' --warm-controls cubic -o '" + out + "'", "--warm-controls"},
      {"'" + kOcp + "' '" + scen + "' --warm '" + (scratch() / "nowhere.json").string() + "' -o '" + out + "'",
       "nowhere.json"},
      {"'" + kOcp + "' '" + scen + "' --eq3-of '" + geo + "' --warm '" + geo + "'", "--eq3-of"},
      {"'" + kOcp + "' '" + scen + "' --frobnicate", "unknown option --frobnicate"},
      {"'" + kOcp + "' '" + scen + "' -o '" + scratch().string() + "'", "cannot write"},
  };
  for (const Case& c : cases) {
    INFO("args: " << c.args);
    const Result r = peer(c.args);
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(r.err.find(c.reason) != std::string::npos);
    REQUIRE(!fs::exists(out));
  }
  // A scenario outside the spec's rules: the start beyond the state bounds.
  nlohmann::json bad = level_flight_scenario(10);
  bad["start"]["v"] = 13.0;
  const Result r = peer("'" + kOcp + "' '" + write("bad.json", bad) + "' -o '" + out + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("start.v") != std::string::npos);
  REQUIRE(!fs::exists(out));
}

TEST_CASE("trajgen_ocp_ipopt solves, writes the OCP trajectory file, exit 0 when feasible", "[ocp][ipopt][tool]") {
  const std::string scen = write("level.json", level_flight_scenario(10));
  const std::string geo = write("geo.json", level_flight_trajectory());
  for (const std::string& mode : {std::string(""), "--warm '" + geo + "'"}) {
    const std::string out = (scratch() / "solved.json").string();
    fs::remove(out);
    const Result r = peer("'" + kOcp + "' '" + scen + "' " + mode + " -o '" + out + "' --max-time 60");
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    std::ifstream f(out);
    const nlohmann::json j = nlohmann::json::parse(f);
    REQUIRE(j.at("kind") == "ocp_lgl");
    REQUIRE(j.at("approach") == (mode.empty() ? "ipopt_cold" : "ipopt_warm"));
    REQUIRE(j.at("status") == "feasible");
    REQUIRE(j.at("qp_iterations") == 0);
    REQUIRE(j.at("cost") == j.at("cost_eq3"));
    REQUIRE(j.at("defect_max").get<double>() <= 1e-6);
    REQUIRE(j.at("points").size() == 31u);
    for (const char* key : {"t", "x", "y", "z", "v", "gamma", "psi", "a", "omega_gamma", "omega_psi", "thrust", "bank",
                            "alpha"})
      REQUIRE(j.at("points").at(15).at(key).is_number());
  }
}

TEST_CASE("trajgen_ocp_ipopt --eq3-of: level flight 2 m below the reference costs eta * 4 * t_f", "[ocp][ipopt][tool]") {
  // L = eta (z - z_d)^2 = 2 * 4 = 8 all along, t_f = 100 m / 8 m/s = 12.5 s:
  // J = 100, by LGL quadrature (exact for a constant) and along the segments.
  const std::string scen = write("ref12.json", level_flight_scenario(12));
  const std::string geo = write("geo.json", level_flight_trajectory());
  const std::string out = (scratch() / "eq3.json").string();
  const Result r = peer("'" + kOcp + "' '" + scen + "' --eq3-of '" + geo + "' -o '" + out + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  std::ifstream f(out);
  const nlohmann::json j = nlohmann::json::parse(f);
  REQUIRE(j.at("final_time").get<double>() == Approx(12.5).epsilon(1e-14));
  REQUIRE(j.at("cost_eq3").get<double>() == Approx(100.0).epsilon(1e-12));
  REQUIRE(j.at("cost_eq3_piecewise").get<double>() == Approx(100.0).epsilon(1e-9));
}

TEST_CASE("trajgen_scenarios writes the bench's draws bit for bit and refuses a foreign folder", "[ocp][tool]") {
  const Spec spec = load_spec(kGeo);
  const fs::path dir = scratch() / "scenarios";
  fs::remove_all(dir);
  Result r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --seed 7 --count 3 -o '" + dir.string() + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  for (unsigned long long seed : {7ULL, 8ULL, 9ULL}) {
    const Scenario s = load_scenario((dir / ("seed_" + std::to_string(seed) + ".json")).string(), &spec);
    REQUIRE(scenario_to_json(s) == scenario_to_json(random_scenario_valid(seed, spec)));
  }
  REQUIRE(!fs::exists(dir / "seed_10.json"));
  // --adversarial and --hard: the draws of `trajgen bench --adversarial` / `--hard`.
  for (const std::string set : {"--adversarial", "--hard"}) {
    INFO(set);
    fs::remove_all(dir);
    r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --seed 3 --count 2 " + set + " -o '" + dir.string() + "'");
    REQUIRE(r.status == 0);
    for (unsigned long long seed : {3ULL, 4ULL}) {
      const Scenario s = load_scenario((dir / ("seed_" + std::to_string(seed) + ".json")).string(), &spec);
      const Scenario drawn = set == "--hard" ? hard_scenario_valid(seed, spec) : adversarial_scenario_valid(seed, spec);
      REQUIRE(scenario_to_json(s) == scenario_to_json(drawn));
      REQUIRE(scenario_to_json(s) != scenario_to_json(random_scenario_valid(seed, spec)));
    }
  }
  r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --adversarial --hard -o '" + dir.string() + "'");
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("give one") != std::string::npos);
  // Run again over its own files: replaced as a whole.
  r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --seed 1 --count 1 -o '" + dir.string() + "'");
  REQUIRE(r.status == 0);
  REQUIRE(fs::exists(dir / "seed_1.json"));
  REQUIRE(!fs::exists(dir / "seed_7.json"));
  // A folder holding anything else is not replaced.
  std::ofstream(dir / "notes.txt") << "mine\n";
  r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --count 2 -o '" + dir.string() + "'");
  REQUIRE(r.status == 2);
  REQUIRE(fs::exists(dir / "notes.txt"));
  REQUIRE(!fs::exists(dir / "seed_2.json"));
  r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "' --count 0 -o '" + dir.string() + "'");
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("--count") != std::string::npos);
  r = sh(TRAJGEN_SCENARIOS_BINARY, "'" + kGeo + "'");
  REQUIRE(r.status == 2);
  REQUIRE(r.err.find("-o DIR") != std::string::npos);
}
