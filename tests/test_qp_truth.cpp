// `trajgen qp` tells the truth: a non-convex P is found before solving (and
// no convex Maros-Meszaros P is flagged), the QPS reader refuses infinities
// that cannot hold, reads QUADOBJ / QMATRIX as the format defines them and
// reads fixed-layout files such as QFORPLAN.
#include <catch2/catch.hpp>
#include "test_qp_data.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <random>
#include <sstream>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include "qp/convexity_check.hpp"
#include "qp/csc_builder.hpp"
#include "qp/qp_harness.hpp"
#include "qp/qps_reader.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

// The upper triangle of a dense symmetric matrix as CSC (zeros left out).
struct UpperCsc {
  CscPattern pattern;
  std::vector<double> values;
};
UpperCsc upper(const Eigen::MatrixXd& M) {
  const int n = static_cast<int>(M.rows());
  CscBuilder b(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i)
      if (M(i, j) != 0.0) b.add(i, j, M(i, j));
  UpperCsc u;
  b.finish(n, u.pattern, u.values);
  return u;
}

bool convex(const Eigen::MatrixXd& M) {
  UpperCsc u = upper(M);
  return check_convexity(u.pattern, u.values).convex;
}

// Q diag(lambda) Q' with a random orthogonal Q.
Eigen::MatrixXd with_eigenvalues(const Eigen::VectorXd& lambda, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  const int n = static_cast<int>(lambda.size());
  Eigen::MatrixXd R(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) R(i, j) = g(rng);
  Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ();
  Eigen::MatrixXd M = Q * lambda.asDiagonal() * Q.transpose();
  return 0.5 * (M + M.transpose());
}

std::vector<fs::path> maros_files() {
  const fs::path base = maros_meszaros_dir();
  const fs::path extended = maros_meszaros_extended_dir();
  std::vector<fs::path> files;
  for (const fs::path& dir : {base, extended}) {
    INFO("Maros-Meszaros data: " << dir.string());
    REQUIRE(fs::is_directory(dir));
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".SIF") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const char* kHeader =
    "NAME          EDGE\n"
    "ROWS\n"
    " N  COST\n"
    " L  LIM\n"
    " E  EQ\n"
    " G  LOW\n"
    "COLUMNS\n"
    "    X1        COST      1.0          LIM       1.0\n"
    "    X1        EQ        1.0          LOW       1.0\n"
    "    X2        COST      1.0          LIM       1.0\n";

// kHeader, then the given lines; the first of them is line 11.
QpInstance read_text(const std::string& tail) {
  std::istringstream in(std::string(kHeader) + tail);
  return read_qps(in, "edge.qps");
}

std::string error_of(const std::string& tail) {
  try {
    read_text(tail);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// min 1/2 x'Px - x1 - x2 with P = [[2, 1], [1, 2]] on the box |x| <= 10:
// x* = (1/3, 1/3), objective -1/3. Only the quadratic section varies.
std::string tiny_qp(const std::string& quadratic) {
  return "NAME          TINY\n"
         "ROWS\n"
         " N  COST\n"
         "COLUMNS\n"
         "    X1        COST      -1.0\n"
         "    X2        COST      -1.0\n"
         "BOUNDS\n"
         " LO BND       X1        -10\n"
         " UP BND       X1        10\n"
         " LO BND       X2        -10\n"
         " UP BND       X2        10\n" +
         quadratic + "ENDATA\n";
}

// A data line of the fixed MPS layout: fields at columns 2, 5, 15, 25, 40, 50
// (values right-aligned in their fields, as writers of that layout do).
std::string fixed(const std::vector<std::string>& fields) {
  const size_t start[] = {2, 5, 15, 25, 40, 50}, width[] = {2, 8, 8, 12, 8, 12};
  std::string line(61, ' ');
  for (size_t k = 0; k < fields.size(); ++k) {
    const bool value = k == 3 || k == 5;
    const size_t at = start[k] - 1 + (value ? width[k] - fields[k].size() : 0);
    line.replace(at, fields[k].size(), fields[k]);
  }
  return line + "\n";
}

}  // namespace

TEST_CASE("non-convex P is detected: -x^2, [[1,2],[2,1]], a random indefinite one", "[qp][truth]") {
  Eigen::MatrixXd concave(1, 1);
  concave << -2.0;  // 1/2 x'Px = -x^2
  CHECK_FALSE(convex(concave));
  Eigen::MatrixXd saddle(2, 2);
  saddle << 1, 2, 2, 1;  // eigenvalues 3 and -1
  CHECK_FALSE(convex(saddle));
  // One eigenvalue of -0.5 among 59 in [1, 100] (dense, 60 entries a row):
  // small beside the diagonal (~50), still beyond the tolerance.
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(60, 1.0, 100.0);
  lambda[17] = -0.5;
  CHECK_FALSE(convex(with_eigenvalues(lambda, 11)));
  // The same spectrum made PSD and singular (10 zero eigenvalues) is convex,
  // and so are a zero P (an LP) and badly scaled diagonals.
  for (int k = 10; k < 20; ++k) lambda[k] = 0.0;
  CHECK(convex(with_eigenvalues(lambda, 11)));
  CHECK(convex(Eigen::MatrixXd::Zero(3, 3)));
  Eigen::MatrixXd scaled(3, 3);
  scaled << 1e8, 0, 0, 0, 1e-8, 1e-9, 0, 1e-9, 1e-8;
  CHECK(convex(scaled));
  // A zero diagonal with a coupling is indefinite however large the rest.
  Eigen::MatrixXd coupled(2, 2);
  coupled << 0, 1, 1, 5;
  CHECK_FALSE(convex(coupled));
}

TEST_CASE("no Maros-Meszaros P is flagged non-convex (both sets)", "[qp][truth][maros]") {
  int checked = 0;
  for (const fs::path& file : maros_files()) {
    QpInstance qp = read_qps_file(file.string());
    ConvexityResult r = check_convexity(qp.pattern.P, qp.P);
    INFO(file.filename().string() << ": pivot " << r.pivot_value << " at " << r.pivot);
    CHECK(r.convex);
    ++checked;
  }
  std::printf("convexity check: %d Maros-Meszaros instances, none flagged\n", checked);
  CHECK(checked >= 66);
}

// Not run by default: the smallest tolerance each instance passes with
// (halved until the check fails), to show the margin of kConvexityTolerance.
TEST_CASE("convexity margin on Maros-Meszaros", "[.margin]") {
  double worst = 0.0;
  std::string worst_name;
  for (const fs::path& file : maros_files()) {
    QpInstance qp = read_qps_file(file.string());
    double tol = kConvexityTolerance;
    while (tol > 1e-18 && check_convexity(qp.pattern.P, qp.P, tol / 2).convex) tol /= 2;
    std::printf("%-12s n=%5d nnz(P)=%6d smallest passing tolerance %.1e\n", file.stem().string().c_str(), qp.pattern.n,
                qp.pattern.P.nnz(), tol);
    if (tol > worst) { worst = tol; worst_name = file.stem().string(); }
  }
  std::printf("largest tolerance needed: %.1e (%s); tolerance %.1e\n", worst, worst_name.c_str(), kConvexityTolerance);
}

TEST_CASE("QPS: infinities that cannot hold are refused with their line", "[qp][truth][reader]") {
  const std::string cols = "RHS\n    RHS       EQ        1.0\n";  // line 11, 12
  CHECK(error_of(cols + "BOUNDS\n LO BND       X1        1e30\nENDATA\n") ==
        "edge.qps:14: BOUNDS: LO 1e30 on column X1 can never hold (|value| >= 1e20 is infinite)");
  CHECK(error_of(cols + "BOUNDS\n FX BND       X2        inf\nENDATA\n") ==
        "edge.qps:14: BOUNDS: FX inf on column X2 can never hold (|value| >= 1e20 is infinite)");
  CHECK(error_of(cols + "BOUNDS\n UP BND       X1        -inf\nENDATA\n") ==
        "edge.qps:14: BOUNDS: UP -inf on column X1 can never hold (|value| >= 1e20 is infinite)");
  CHECK(error_of(cols + "BOUNDS\n UP BND       X1        -1e30\nENDATA\n") ==
        "edge.qps:14: BOUNDS: UP -1e30 on column X1 can never hold (|value| >= 1e20 is infinite)");
  CHECK(error_of(cols + "BOUNDS\n LO BND       X1        nan\nENDATA\n") == "edge.qps:14: \"nan\" is NaN");
  CHECK(error_of("RHS\n    RHS       EQ        inf\nENDATA\n") ==
        "edge.qps:12: RHS: row EQ (= ) with right-hand side inf can never hold");
  CHECK(error_of("RHS\n    RHS       LIM       -1e30\nENDATA\n") ==
        "edge.qps:12: RHS: row LIM (<=) with right-hand side -1e30 can never hold");
  CHECK(error_of("RHS\n    RHS       LOW       1e30\nENDATA\n") ==
        "edge.qps:12: RHS: row LOW (>=) with right-hand side 1e30 can never hold");
  CHECK(error_of("RHS\n    RHS       COST      -inf\nENDATA\n") ==
        "edge.qps:12: RHS: objective constant -inf is infinite");
  CHECK(error_of("RHS\n    RHS       LIM       1e30\nRANGES\n    RNG       LIM       4\nENDATA\n") ==
        "edge.qps:14: RANGES: row LIM has an infinite right-hand side; a range on it means nothing");
  // Bounds that contradict each other: the line of the last bound of that column.
  CHECK(error_of("BOUNDS\n UP BND       X1        1\n LO BND       X1        2\nENDATA\n") ==
        "edge.qps:13: BOUNDS: column X1 has lower bound 2 above upper bound 1");

  // What is accepted: UP +1e30 / LO -1e30 mean "no bound", L <= +inf drops the row.
  QpInstance qp = read_text(
      "RHS\n    RHS       LIM       1e30\n    RHS       LOW       -inf\n"
      "BOUNDS\n UP BND       X1        1e30\n LO BND       X2        -1e30\nENDATA\n");
  CHECK(qp.pattern.p == 1);  // EQ
  CHECK(qp.pattern.m == 1);  // only x1 >= 0 is left
  CHECK(qp.h == std::vector<double>{-0.0});
}

TEST_CASE("QPS: QUADOBJ is one triangle, QMATRIX the full matrix; a mirrored QUADOBJ is refused",
          "[qp][truth][reader]") {
  const std::string lower = "QUADOBJ\n    X1        X1        2.0\n    X2        X1        1.0\n"
                            "    X2        X2        2.0\n";
  const std::string full = "    X1        X1        2.0\n    X1        X2        1.0\n"
                           "    X2        X1        1.0\n    X2        X2        2.0\n";
  std::vector<QpInstance> qps;
  for (const std::string& quad : {lower, "QMATRIX\n" + full, "QSECTION\n" + full}) {
    std::istringstream in(tiny_qp(quad));
    qps.push_back(read_qps(in, "tiny.qps"));
    INFO(quad);
    CHECK(qps.back().P == std::vector<double>{2.0, 1.0, 2.0});
  }
  fs::path dir = make_temp_dir("trajgen-test-quad");
  CompiledQpSolver solver(qps[0].pattern, dir);
  for (const QpRunResult& r : solver.run(qps)) {
    CHECK(r.status == 0);
    CHECK(std::abs(r.objective + 1.0 / 3.0) <= 1e-8);
  }
  fs::remove_all(dir);

  std::istringstream mirrored(tiny_qp("QUADOBJ\n" + full));  // QUADOBJ is line 12
  CHECK_THROWS_WITH(read_qps(mirrored, "tiny.qps"),
                    "tiny.qps:15: QUADOBJ: (X2, X1) mirrors (X1, X2) at line 14; QUADOBJ lists one triangle, "
                    "a full symmetric matrix belongs in QMATRIX");
  std::istringstream twice(tiny_qp("QUADOBJ\n    X1        X1        2.0\n    X1        X1        2.0\n"));
  CHECK_THROWS_WITH(read_qps(twice, "tiny.qps"), "tiny.qps:14: QUADOBJ: entry (X1, X1) given twice (also at line 13)");
}

TEST_CASE("QPS: a fixed-layout file with blanks in names (QFORPLAN) is read", "[qp][truth][reader]") {
  const fs::path file = maros_meszaros_extended_dir() / "QFORPLAN.SIF";
  INFO(file.string());
  REQUIRE(fs::exists(file));
  QpInstance qp = read_qps_file(file.string());
  // reference.csv: n 421, m 161 constraint rows (here split into A and G,
  // bounds added as G rows).
  CHECK(qp.pattern.n == 421);
  CHECK(qp.pattern.P.nnz() > 0);
  // The same layout in a tiny file, solved: min 1/2 (x^2 + y^2) - x - y
  // with x + y <= 1 named "ROW 1", columns "X 1", "Y 1": x = y = 1/2, -3/4.
  std::istringstream in("NAME          FIXED\nROWS\n" + fixed({"N", "OBJ"}) + fixed({"L", "ROW 1"}) + "COLUMNS\n" +
                         fixed({"", "X 1", "OBJ", "-1.", "ROW 1", "1."}) +
                         fixed({"", "Y 1", "OBJ", "-1.", "ROW 1", "1."}) + "RHS\n" +
                         fixed({"", "RHS 1", "ROW 1", "1."}) + "BOUNDS\n" + fixed({"UP", "BND 1", "X 1", "5."}) +
                         fixed({"UP", "BND 1", "Y 1", "5."}) + "QUADOBJ\n" + fixed({"", "X 1", "X 1", "1."}) +
                         fixed({"", "Y 1", "Y 1", "1."}) + "ENDATA\n");
  QpInstance small = read_qps(in, "fixed.qps");
  REQUIRE(small.pattern.n == 2);
  fs::path dir = make_temp_dir("trajgen-test-fixed");
  CompiledQpSolver solver(small.pattern, dir);
  QpRunResult r = solver.run({small}).at(0);
  CHECK(r.status == 0);
  CHECK(std::abs(r.objective + 0.75) <= 1e-8);
  fs::remove_all(dir);
}
