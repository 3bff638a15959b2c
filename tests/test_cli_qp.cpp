// `trajgen qp` on the command line: usage errors exit 2, a non-convex QP is
// reported as non_convex (exit 1), an unbounded one as dual_infeasible
// (exit 1), a directory is named as such.
#include "test_cli_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include "qp/qp_harness.hpp"

namespace fs = std::filesystem;


namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The JSON line of a run (the first line of its output that parses).
nlohmann::json status_line(const std::string& output) {
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
  FAIL("no JSON line in: " << output);
  return {};
}

// A QPS file with variables X1, X2, ... of linear costs q, the bounds given
// as "TYPE COLUMN [VALUE]" and the quadratic section given.
fs::path write_qps(const fs::path& dir, const std::string& name, const std::vector<double>& q,
                   const std::vector<std::string>& bounds, const std::string& quadobj) {
  std::ofstream f(dir / name);
  f << "NAME          " << name << "\nROWS\n N  COST\nCOLUMNS\n";
  for (size_t j = 0; j < q.size(); ++j) f << "    X" << j + 1 << "        COST      " << q[j] << "\n";
  f << "BOUNDS\n";
  for (const std::string& bound : bounds) {
    std::istringstream b(bound);
    std::string type, column, value;
    b >> type >> column >> value;
    f << " " << type << " BND       " << column << "        " << value << "\n";
  }
  f << quadobj << "ENDATA\n";
  return dir / name;
}

}  // namespace

TEST_CASE("trajgen qp: usage errors exit 2", "[cli][qp]") {
  const fs::path dir = trajgen::make_temp_dir("trajgen-test-cli-qp");
  const fs::path ok = write_qps(dir, "ok.qps", {1.0}, {"UP X1 1"}, "QUADOBJ\n    X1        X1        1.0\n");
  for (const std::string& args :
       {std::string("qp"), "qp --bogus " + quoted(ok), "qp " + quoted(ok) + " " + quoted(ok),
        "qp " + quoted(ok) + " --tolerance", "qp " + quoted(ok) + " --tolerance abc",
        "qp " + quoted(ok) + " --tolerance 2", "qp " + quoted(ok) + " --tolerance nan",
        "qp " + quoted(ok) + " --emit", "qp " + quoted(ok) + " --max-iterations 0",
        "qp " + quoted(ok) + " --max-iterations 101", "qp " + quoted(ok) + " --max-iterations 2.5"}) {
    const cli_test::Run r = cli_test::trajgen(args);
    INFO(args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("trajgen qp: ") == 0);
  }
  const cli_test::Run help = cli_test::trajgen("qp --help");
  CHECK(help.exit_code == 0);
  CHECK(help.output.find("non_convex") != std::string::npos);
  // A directory is said to be one, with its path.
  const cli_test::Run d = cli_test::trajgen("qp " + quoted(dir));
  INFO(d.output);
  CHECK(d.exit_code == 2);
  CHECK(d.output == "trajgen qp: " + dir.string() + ": is a directory, not a QP instance (QP JSON or QPS file)\n");
  fs::remove_all(dir);
}

TEST_CASE("trajgen qp: non-convex QPs are reported as non_convex, exit 1", "[cli][qp]") {
  const fs::path dir = trajgen::make_temp_dir("trajgen-test-cli-qp");
  // min -x^2 on [-1, 2] (true optimum -4 at x = 2).
  const fs::path concave = write_qps(dir, "concave.qps", {0.0}, {"LO X1 -1", "UP X1 2"},
                                     "QUADOBJ\n    X1        X1        -2.0\n");
  // P = [[1, 2], [2, 1]] on the box [-1, 1]^2, as QP JSON.
  std::ofstream(dir / "saddle.json") << R"({"n": 2, "p": 0, "m": 4,
    "P": {"colptr": [0, 1, 3], "rowind": [0, 0, 1], "values": [1, 2, 1]}, "q": [0, 0],
    "A": {"colptr": [0, 0, 0], "rowind": [], "values": []}, "b": [],
    "G": {"colptr": [0, 2, 4], "rowind": [0, 1, 2, 3], "values": [1, -1, 1, -1]}, "h": [1, 1, 1, 1]})";
  for (const fs::path& file : {concave, dir / "saddle.json"}) {
    const cli_test::Run r = cli_test::trajgen("qp " + quoted(file));
    INFO(file.string() << "\n" << r.output);
    CHECK(r.exit_code == 1);
    const nlohmann::json line = status_line(r.output);
    CHECK(line["status"] == "non_convex");
    CHECK(line["objective"].is_null());
  }
  fs::remove_all(dir);
}

TEST_CASE("trajgen qp: unbounded QPs are dual_infeasible, exit 1", "[cli][qp]") {
  const fs::path dir = trajgen::make_temp_dir("trajgen-test-cli-qp");
  // min -x s.t. x >= 0 (P = 0).
  const fs::path lp = write_qps(dir, "ray.qps", {-1.0}, {"LO X1 0"}, "");
  // min x1 - x2 + x1^2, x1 free, x2 >= 0 free above: P = diag(2, 0) is PSD
  // and singular, the ray is (0, 1).
  const fs::path flat = write_qps(dir, "flat.qps", {1.0, -1.0}, {"FR X1", "LO X2 0"},
                                  "QUADOBJ\n    X1        X1        2.0\n    X2        X2        0.0\n");
  for (const fs::path& file : {lp, flat}) {
    const cli_test::Run r = cli_test::trajgen("qp " + quoted(file));
    INFO(file.string() << "\n" << r.output);
    CHECK(r.exit_code == 1);
    CHECK(status_line(r.output)["status"] == "dual_infeasible");
  }
  fs::remove_all(dir);
}

TEST_CASE("trajgen qp: QFORPLAN (fixed layout) reaches its reference optimum", "[cli][qp]") {
  // reference.csv of maros_meszaros_extended: 7.4566315e+09 (8 digits). At
  // 1e-12 it needs 45 iterations, more than the emitted default of 40.
  const fs::path file = fs::path(TRAJGEN_SOURCE_DIR).parent_path() / "shared" / "data" /
                        "maros_meszaros_extended" / "QFORPLAN.SIF";
  const fs::path found = fs::exists(file) ? file : fs::path("/work/shared/data/maros_meszaros_extended/QFORPLAN.SIF");
  REQUIRE(fs::exists(found));
  const cli_test::Run r = cli_test::trajgen("qp " + quoted(found) + " --max-iterations 100");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const nlohmann::json line = status_line(r.output);
  CHECK(line["status"] == "solved");
  CHECK(std::abs(line["objective"].get<double>() - 7.4566315e9) <= 1e-6 * 7.4566315e9);
}
