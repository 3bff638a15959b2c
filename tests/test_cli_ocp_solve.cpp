// `trajgen solve OCP_SPEC SCENARIO` and `trajgen refine` end to end: the OCP
// trajectory file (docs/ocp.md), its fields and node count, exit statuses,
// the pipeline --geometric, bad input refused with exit 2 and nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {
const std::string kOcp = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";
const std::string kGeo = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json";
const std::string kExample = std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json";

// The file's shape: every field of docs/ocp.md, 31 nodes at t_f (tau + 1)/2.
void check_file(const nlohmann::json& j, const std::string& approach) {
  CHECK(j.at("kind") == "ocp_lgl");
  CHECK(j.at("approach") == approach);
  for (const char* k : {"iterations", "qp_iterations"}) CHECK(j.at(k).is_number_integer());
  for (const char* k : {"solve_time_s", "final_time", "cost", "cost_eq3", "defect_max"}) CHECK(j.at(k).is_number());
  CHECK(j.at("cost") == j.at("cost_eq3"));
  REQUIRE(j.at("points").size() == 31);
  const double tf = j.at("final_time");
  CHECK(j["points"][0]["t"] == 0.0);
  CHECK(std::abs(j["points"][30]["t"].get<double>() - tf) <= 1e-12 * tf);
  for (const auto& p : j["points"])
    for (const char* k : {"t", "x", "y", "z", "v", "gamma", "psi", "a", "omega_gamma", "omega_psi", "thrust", "bank",
                          "alpha"})
      CHECK(p.at(k).is_number());
}
}  // namespace

TEST_CASE("trajgen solve OCP_SPEC and trajgen refine write the OCP trajectory file") {
  const fs::path dir = scratch_dir("ocpsolve", "cli");
  const Run cold = trajgen("solve " + kOcp + " " + kExample + " -o " + (dir / "cold.json").string());
  INFO(cold.output);
  // example.json from the straight line: not feasible within 60 iterations (docs/ocp.md)
  CHECK((cold.exit_code == 0 || cold.exit_code == 1));
  const nlohmann::json cj = nlohmann::json::parse(slurp(dir / "cold.json"));
  check_file(cj, "ocp_cold");
  CHECK((cold.exit_code == 0) == (cj.at("status") == "feasible"));

  const Run geo = trajgen("solve " + kGeo + " " + kExample + " -o " + (dir / "geo.json").string());
  REQUIRE(geo.exit_code == 0);
  const Run warm = trajgen("refine " + kOcp + " " + kExample + " " + (dir / "geo.json").string() + " -o " +
                           (dir / "warm.json").string());
  INFO(warm.output);
  CHECK(warm.exit_code == 0);
  const nlohmann::json wj = nlohmann::json::parse(slurp(dir / "warm.json"));
  check_file(wj, "ocp_warm");
  CHECK(wj.at("status") == "feasible");
  CHECK(wj.at("defect_max").get<double>() <= 1e-6);

  // the pipeline gives the same nodes as the two commands
  const Run pipe = trajgen("refine " + kOcp + " " + kExample + " --geometric " + kGeo + " -o " +
                           (dir / "pipe.json").string());
  CHECK(pipe.exit_code == 0);
  const nlohmann::json pj = nlohmann::json::parse(slurp(dir / "pipe.json"));
  CHECK(pipe.output.find("the geometric solve (ascent_n30) ended feasible") != std::string::npos);
  CHECK_FALSE(pj.contains("geometric_status"));  // the file's fields are fixed
  CHECK(pj.at("points") == wj.at("points"));

  // --help of both
  CHECK(trajgen("refine --help").output.find("--geometric") != std::string::npos);
  CHECK(trajgen("solve " + kOcp + " --help").output.find("ocp_lgl") != std::string::npos);
}

TEST_CASE("trajgen refine says so when the path between the nodes enters a body") {
  // Adversarial seed 78: feasible at the nodes (the claim, and the checker's
  // verdict), while the collocation polynomial passes through a small body
  // between two nodes. The command says so on stderr beside the claim, and
  // `trajgen check` flies the path into the body.
  // tests/scenarios/adversarial_78.json is adversarial_scenario_valid(78) of
  // problems/ascent_n30.json (`trajgen_scenarios ... --adversarial`).
  const fs::path dir = scratch_dir("ocpbetween", "cli");
  const fs::path scen = fs::path(TRAJGEN_SOURCE_DIR) / "tests" / "scenarios" / "adversarial_78.json";
  const Run r = trajgen("refine " + kOcp + " " + scen.string() + " --geometric " + kGeo + " -o " +
                        (dir / "warm.json").string());
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("feasible at the nodes, but the collocation polynomial between them enters a body") !=
        std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "warm.json"));
  CHECK(j.at("status") == "feasible");
  CHECK(j.at("between_min_h").get<double>() < 0.0);
  const Run c = trajgen("check " + kOcp + " " + scen.string() + " " + (dir / "warm.json").string());
  CHECK(c.exit_code == 0);
  CHECK(c.output.find("flown: enters") != std::string::npos);
  // --clear-between: the same nodes, not called feasible
  const Run strict = trajgen("refine " + kOcp + " " + scen.string() + " --geometric " + kGeo + " --clear-between -o " +
                             (dir / "strict.json").string());
  INFO(strict.output);
  CHECK(strict.exit_code == 1);
  CHECK(strict.output.find("status enters_between_nodes") != std::string::npos);
  const nlohmann::json sj = nlohmann::json::parse(slurp(dir / "strict.json"));
  CHECK(sj.at("status") == "enters_between_nodes");
  CHECK(sj.at("points") == j.at("points"));
  CHECK(sj.at("between_min_h") == j.at("between_min_h"));
  // the example's answer is clear between its nodes: no such line, and feasible under --clear-between too
  const Run clear = trajgen("refine " + kOcp + " " + kExample + " --geometric " + kGeo + " --clear-between -o " +
                            (dir / "clear.json").string());
  CHECK(clear.exit_code == 0);
  CHECK(clear.output.find("enters a body") == std::string::npos);
  CHECK(nlohmann::json::parse(slurp(dir / "clear.json")).at("status") == "feasible");
}

TEST_CASE("trajgen refine refuses bad input with exit 2, writing nothing") {
  const fs::path dir = scratch_dir("ocprefine", "cli");
  spit(dir / "bad.json", "{\"points\": 3}");
  for (const std::string& args :
       {"refine " + kOcp + " " + kExample + " " + (dir / "missing.json").string() + " -o " + (dir / "o.json").string(),
        "refine " + kOcp + " " + kExample + " " + (dir / "bad.json").string() + " -o " + (dir / "o.json").string(),
        "refine " + kOcp + " " + kExample + " -o " + (dir / "o.json").string(),
        "solve " + kOcp + " " + (dir / "missing.json").string() + " -o " + (dir / "o.json").string(),
        "refine " + kOcp + " " + kExample + " --geometric " + kOcp + " -o " + (dir / "o.json").string()}) {
    const Run r = trajgen(args);
    INFO(args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK_FALSE(fs::exists(dir / "o.json"));
  }
}
