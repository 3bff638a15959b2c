// The trajgen command line end to end: usage errors, bad input, nothing
// half-written, a full solve verified by check, and same input -> same bytes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <tuple>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::Run;
Run run(const std::string& arguments) { return cli_test::trajgen(arguments); }

fs::path scratch(const std::string& name) { return cli_test::scratch_dir("cli_test", name); }

using cli_test::slurp;
const std::string kSpec = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json";
const std::string kScenario = std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json";

}  // namespace

TEST_CASE("usage errors exit 2 with a one-line reason") {
  CHECK(run("").exit_code == 2);
  const Run unknown = run("frobnicate");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.output.find("unknown command 'frobnicate'") != std::string::npos);
  const Run bad_option = run("generate " + kSpec + " -o /tmp/x --bogus");
  CHECK(bad_option.exit_code == 2);
  CHECK(bad_option.output.find("--bogus") != std::string::npos);
  const Run bad_number = run("bench " + kSpec + " --count 12x");
  CHECK(bad_number.exit_code == 2);
  CHECK(bad_number.output.find("--count takes a whole number") != std::string::npos);
  for (const char* c : {"generate", "qp", "solve", "check", "bench", "bench-qp"}) {
    const Run help = run(std::string(c) + " --help");
    INFO(c);
    CHECK(help.exit_code == 0);
    CHECK(help.output.find("usage: trajgen") != std::string::npos);
  }
}

TEST_CASE("generate refuses a bad spec, names the field, writes nothing") {
  const fs::path dir = scratch("badspec");
  nlohmann::json spec = nlohmann::json::parse(slurp(kSpec));
  spec["vehicle"]["mass"] = -1.0;
  std::ofstream(dir / "bad.json") << spec.dump();
  const Run r = run("generate " + (dir / "bad.json").string() + " -o " + (dir / "out").string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("vehicle.mass") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  // nothing left beside the target either
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += (e.path().filename() != "bad.json");
  CHECK(entries == 0);
}

TEST_CASE("the geometric commands refuse an ocp_lgl spec for now, naming its kind, writing nothing") {
  // problems/ocp_n30.json is parsed, validated, generated and solved
  // (docs/ocp.md; `solve` and `refine`: tests/test_cli_ocp_solve.cpp); the
  // other commands are the next steps of issue 11.
  const std::string ocp = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";
  const fs::path dir = scratch("ocpkind");
  for (const std::string command :
       {"bench " + ocp + " --count 1", "library " + ocp + " -o " + (dir / "lib.so").string(),
        "bench-qp " + ocp}) {  // solve/refine (test_cli_ocp_solve) and check (test_cli_check_ocp) take one
    const Run r = run(command);
    INFO(command << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("ocp_n30.json: kind: \"ocp_lgl\" is an optimal-control spec") != std::string::npos);
    CHECK(r.output.find("not implemented yet") != std::string::npos);
  }
  CHECK(fs::is_empty(dir));
}

TEST_CASE("generate takes an ocp_lgl spec: the OCP's folder, the same bytes as committed") {
  const std::string ocp = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";
  const fs::path dir = scratch("ocpgen");
  const Run r = run("generate " + ocp + " -o " + (dir / "out").string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("ocp_n30: wrote") != std::string::npos);
  CHECK(r.output.find("31 LGL nodes") != std::string::npos);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "out")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"report.json", "tg_names.h", "tg_ocp_layout.c", "tg_ocp_layout.h",
                                          "tg_qp.c", "tg_qp.h", "trajgen_ocp_solver.h"});
  const fs::path committed = fs::path(TRAJGEN_SOURCE_DIR) / "generated" / "ocp_n30";
  for (const std::string& f : names) {
    INFO(f);
    CHECK(slurp(dir / "out" / f) == slurp(committed / f));
  }
  // Regenerating over it (and over a geometric folder) replaces it whole.
  const Run again = run("generate " + ocp + " -o " + (dir / "out").string());
  CHECK(again.exit_code == 0);
  const Run geometric = run("generate " + kSpec + " -o " + (dir / "out").string());
  CHECK(geometric.exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "out" / "tg_ocp_layout.h"));
  const Run back = run("generate " + ocp + " -o " + (dir / "out").string());
  CHECK(back.exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "out" / "tg_layout.h"));
  CHECK(fs::exists(dir / "out" / "tg_ocp_layout.h"));
}

TEST_CASE("generate refuses a bad ocp_lgl spec, naming the field, writing nothing") {
  const std::string ocp = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json";
  const fs::path dir = scratch("badocp");
  for (const auto& [pointer, value, field] :
       {std::tuple{"/nodes", nlohmann::json(1), std::string("nodes")},
        std::tuple{"/final_time/lo", nlohmann::json(-1.0), std::string("final_time.lo")},
        std::tuple{"/vehicle/mass", nlohmann::json(-1.0), std::string("vehicle.mass")},
        std::tuple{"/scp/defect_tolerance", nlohmann::json("x"), std::string("scp.defect_tolerance")}}) {
    nlohmann::json spec = nlohmann::json::parse(slurp(ocp));
    spec[nlohmann::json::json_pointer(pointer)] = value;
    std::ofstream(dir / "bad.json") << spec.dump();
    const Run r = run("generate " + (dir / "bad.json").string() + " -o " + (dir / "out").string());
    INFO(pointer << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("bad.json: " + field + ":") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) entries += (e.path().filename() != "bad.json");
    CHECK(entries == 0);
  }
}

TEST_CASE("solve refuses a bad scenario and writes no trajectory") {
  const fs::path dir = scratch("badscenario");
  nlohmann::json sc = nlohmann::json::parse(slurp(kScenario));
  sc["obstacles"][1]["semi_axes"][2] = -3.0;
  std::ofstream(dir / "bad.json") << sc.dump();
  const Run r = run("solve " + kSpec + " " + (dir / "bad.json").string() + " -o " +
                    (dir / "traj.json").string());
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("obstacles[1].semi_axes[2]") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "traj.json"));
}

TEST_CASE("solve gives a trajectory that check verifies, the same bytes twice") {
  const fs::path dir = scratch("solve");
  const std::string t1 = (dir / "t1.json").string(), t2 = (dir / "t2.json").string();
  const Run s1 = run("solve " + kSpec + " " + kScenario + " -o " + t1 + " --plot " +
                     (dir / "t.svg").string() + " --dump-qp " + (dir / "qps").string());
  INFO(s1.output);
  REQUIRE(s1.exit_code == 0);
  const nlohmann::json j1 = nlohmann::json::parse(slurp(t1));
  CHECK(j1["status"] == "feasible");
  CHECK(j1["points"].size() == 32);
  CHECK(fs::file_size(dir / "t.svg") > 1000);

  const Run c = run("check " + kSpec + " " + kScenario + " " + t1);
  INFO(c.output);
  // The runtime's claim covers the points and the segments (issue 8): the
  // checker must agree with both.
  CHECK(c.exit_code == 0);

  // Every SCP subproblem was dumped, and the dumps are QP instances.
  int dumps = 0;
  for (const auto& e : fs::directory_iterator(dir / "qps")) {
    const nlohmann::json q = nlohmann::json::parse(slurp(e.path()));
    CHECK(q.contains("P"));
    CHECK(q["n"].get<int>() > 0);
    ++dumps;
  }
  CHECK(dumps == j1["iterations"].get<int>());

  REQUIRE(run("solve " + kSpec + " " + kScenario + " -o " + t2).exit_code == 0);
  nlohmann::json j2 = nlohmann::json::parse(slurp(t2));
  nlohmann::json a = j1, b = j2;
  a.erase("solve_time_s");
  b.erase("solve_time_s");
  CHECK(a.dump() == b.dump());
}
