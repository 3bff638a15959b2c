// `trajgen qp` through run_qp_command (cli/qp_command.cpp): a QPS file and
// the same QP as JSON found by content, a missing file, a non-convex QP.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "qp/qp_harness.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"
#include "test_cli_support.hpp"
#include "test_qp_data.hpp"

using namespace trajgen;
namespace fs = std::filesystem;
using cli_test::slurp;

TEST_CASE("qp command solves a QPS file and prints one JSON line", "[cli][qp]") {
  fs::path dir = make_temp_dir("trajgen-test-cmd");
  std::ostringstream out, err;
  int rc = run_qp_command({(maros_meszaros_dir() / "HS21.SIF").string(), "--emit", (dir / "hs21").string()}, out, err);
  INFO(err.str());
  REQUIRE(rc == 0);
  nlohmann::json line = nlohmann::json::parse(out.str());
  CHECK(line["status"] == "solved");
  CHECK(std::abs(line["objective"].get<double>() + 99.96) <= 1e-9 * 99.96);
  CHECK(line["iterations"].get<int>() > 0);
  CHECK(line["solve_time_s"].get<double>() > 0);
  CHECK(fs::exists(dir / "hs21" / "tg_qp.c"));
  // The same QP as JSON, found by content (no extension).
  {
    std::istringstream in(slurp(maros_meszaros_dir() / "HS21.SIF"));
    QpInstance qp = read_qps(in, "HS21");
    std::ofstream(dir / "hs21_dump") << qp_to_json(qp).dump();
  }
  std::ostringstream out2, err2;
  REQUIRE(run_qp_command({(dir / "hs21_dump").string()}, out2, err2) == 0);
  CHECK(std::abs(nlohmann::json::parse(out2.str())["objective"].get<double>() + 99.96) <= 1e-9 * 99.96);
  std::ostringstream out3, err3;
  CHECK(run_qp_command({(dir / "missing.sif").string()}, out3, err3) != 0);
  const std::string message = err3.str();
  CHECK(message.find("cannot open file") != std::string::npos);
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  fs::remove_all(dir);
}

TEST_CASE("the qp command reports non_convex and exits 1 instead of solving", "[cli][qp]") {
  fs::path dir = make_temp_dir("trajgen-test-truth");
  const fs::path file = dir / "concave.qps";
  // min -x^2 on [-1, 2]: the optimum is x = 2, objective -4; an interior
  // point method converges to the stationary point x = 0.
  std::ofstream(file) << "NAME          CONCAVE\nROWS\n N  COST\nCOLUMNS\n    X1        COST      0.0\n"
                         "BOUNDS\n LO BND       X1        -1\n UP BND       X1        2\n"
                         "QUADOBJ\n    X1        X1        -2.0\nENDATA\n";
  std::ostringstream out, err;
  const int rc = run_qp_command({file.string()}, out, err);
  INFO(out.str() << err.str());
  CHECK(rc == 1);
  CHECK(nlohmann::json::parse(out.str())["status"] == "non_convex");
  fs::remove_all(dir);
}
