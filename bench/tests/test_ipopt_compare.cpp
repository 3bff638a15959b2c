// trajgen_compare end to end (Ipopt side only, so it does not depend on the
// state of the trajgen runtime): output, JSON rows, and that a scenario's
// Ipopt answer does not depend on which solves ran before it.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

nlohmann::json run_compare(const std::string& args) {
  const std::string json = "/tmp/trajgen_test_compare.json";
  std::remove(json.c_str());
  const std::string cmd = std::string("'") + TRAJGEN_COMPARE_BINARY + "' " + TRAJGEN_SOURCE_DIR +
                          "/problems/ascent_n5.json --ipopt-only --json " + json + " " + args +
                          " > /tmp/trajgen_test_compare.txt 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream f(json);
  return nlohmann::json::parse(f);
}

}  // namespace

TEST_CASE("trajgen_compare writes one row per scenario with the Ipopt outcome", "[compare]") {
  const nlohmann::json j = run_compare("--count 4 --seed 1");
  REQUIRE(j.at("count") == 4);
  REQUIRE(j.at("scenarios").size() == 4);
  for (const auto& row : j.at("scenarios")) {
    const auto& ip = row.at("ipopt");
    REQUIRE(ip.at("status").is_string());
    REQUIRE(!ip.at("status").get<std::string>().empty());
    // "feasible" is claimed only with the verifier's agreement.
    if (ip.at("status") == "feasible") REQUIRE(ip.at("verified") == true);
  }
  std::ifstream txt("/tmp/trajgen_test_compare.txt");
  const std::string text((std::istreambuf_iterator<char>(txt)), std::istreambuf_iterator<char>());
  REQUIRE(text.find("verified feasible") != std::string::npos);
}

TEST_CASE("an Ipopt answer does not depend on the solves before it", "[compare]") {
  const nlohmann::json after = run_compare("--count 4 --seed 1");
  const nlohmann::json alone = run_compare("--count 1 --seed 4");
  const auto& a = after.at("scenarios").at(3).at("ipopt");
  const auto& b = alone.at("scenarios").at(0).at("ipopt");
  REQUIRE(after.at("scenarios").at(3).at("seed") == 4);
  REQUIRE(a.at("status") == b.at("status"));
  REQUIRE(a.at("iterations") == b.at("iterations"));
  REQUIRE(a.at("cost") == b.at("cost"));  // bit for bit
}

TEST_CASE("multistart on a hard scenario: every start tried, the reference file says what was found", "[compare]") {
  const std::string ref = "/tmp/trajgen_test_reference.json";
  std::remove(ref.c_str());
  const nlohmann::json j = run_compare("--count 1 --seed 3 --hard --multistart --ipopt-max-iter 60 --max-starts 4 --reference " + ref);
  const auto& row = j.at("scenarios").at(0);
  const auto& starts = row.at("ipopt_multistart").at("starts");
  REQUIRE(starts.size() == 4);  // capped (all: the runtime's 7 x 3 shapes), the straight line first
  REQUIRE(starts.at(0).at("start") == "line");
  REQUIRE(starts.at(0).at("status") == row.at("ipopt").at("status"));  // the paper's start is shape 0
  bool any = false;
  for (const auto& s : starts) {
    REQUIRE(s.at("status") != "worker_failed");
    any = any || s.at("verified").get<bool>();
  }
  REQUIRE(row.at("ipopt_multistart").at("verified") == any);
  std::ifstream f(ref);
  const nlohmann::json r = nlohmann::json::parse(f);
  REQUIRE(r.at("generator") == "hard_scenario_valid");
  REQUIRE(r.at("scenarios").size() == 1);
  REQUIRE(r.at("scenarios").at(0).at("feasible_known") == any);
  REQUIRE(r.at("scenarios").at(0).at("starts_tried") == 4);
  if (any) REQUIRE(r.at("scenarios").at(0).at("best_cost").get<double>() > 0);
}
