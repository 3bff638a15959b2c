// Primal-infeasible and dual-infeasible (unbounded) QPs get those statuses,
// with certificates that hold.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include "qp/csc_builder.hpp"
#include "qp/qp_harness.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_forms.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

// min 1/2 x'Px + q'x s.t. G x <= h on n = 3 variables, dense G rows given.
QpInstance small_qp(const std::vector<double>& pdiag, const std::vector<double>& q,
                    const std::vector<std::vector<double>>& G, const std::vector<double>& h,
                    const std::vector<std::vector<double>>& A = {}, const std::vector<double>& b = {}) {
  const int n = static_cast<int>(q.size());
  CscBuilder P(n), Ab(n), Gb(n);
  for (int j = 0; j < n; ++j) P.add(j, j, pdiag[j]);  // keep the diagonal in the pattern even if 0
  for (size_t r = 0; r < G.size(); ++r)
    for (int j = 0; j < n; ++j)
      if (G[r][j] != 0) Gb.add(static_cast<int>(r), j, G[r][j]);
  for (size_t r = 0; r < A.size(); ++r)
    for (int j = 0; j < n; ++j)
      if (A[r][j] != 0) Ab.add(static_cast<int>(r), j, A[r][j]);
  QpInstance qp;
  qp.pattern.n = n;
  qp.pattern.p = static_cast<int>(A.size());
  qp.pattern.m = static_cast<int>(G.size());
  P.finish(n, qp.pattern.P, qp.P);
  Ab.finish(qp.pattern.p, qp.pattern.A, qp.A);
  Gb.finish(qp.pattern.m, qp.pattern.G, qp.G);
  qp.q = q;
  qp.h = h;
  qp.b = b;
  return qp;
}

struct FormResult {
  std::string form;
  QpRunResult r;
};

// The QP solved by the solver of every KKT form.
std::vector<FormResult> solve_all(const QpInstance& qp) {
  std::vector<FormResult> out;
  for (const NamedKktForm& form : kkt_forms()) {
    fs::path dir = make_temp_dir("trajgen-test-infeas");
    CompiledQpSolver solver(qp.pattern, dir, form.options);
    out.push_back({form.name, solver.run({qp}).at(0)});
    fs::remove_all(dir);
  }
  return out;
}

}  // namespace

TEST_CASE("contradictory bounds are primal infeasible", "[qp][infeasible]") {
  // x0 <= -1 and x0 >= 1, plus harmless rows.
  QpInstance qp = small_qp({1, 1, 1}, {1, -1, 0.5},
                           {{1, 0, 0}, {-1, 0, 0}, {0, 1, 1}, {1, 1, 1}}, {-1, -1, 4, 10});
  for (const auto& [form, r] : solve_all(qp)) {
    INFO(form << " form");
    INFO("status " << qp_status_name(r.status) << " after " << r.iterations);
    CHECK(r.status == 2);
    // The certificate: z >= 0 with G'z ~ 0 and h'z < 0.
    double hz = 0, gz[3] = {0, 0, 0};
    for (int j = 0; j < 3; ++j)
      for (int t = qp.pattern.G.colptr[j]; t < qp.pattern.G.colptr[j + 1]; ++t)
        gz[j] += qp.G[t] * r.z[qp.pattern.G.rowind[t]];
    for (int i = 0; i < qp.pattern.m; ++i) {
      CHECK(r.z[i] >= 0);
      hz += qp.h[i] * r.z[i];
    }
    CHECK(hz < 0);
    for (double g : gz) CHECK(std::abs(g) <= 1e-6 * -hz);
  }
}

TEST_CASE("inconsistent equality and inequality are primal infeasible", "[qp][infeasible]") {
  // x0 + x1 = 5 but x0 <= 1, x1 <= 1.
  QpInstance qp = small_qp({1, 1, 0}, {0, 0, 1}, {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {1, 1, 0},
                           {{1, 1, 0}}, {5});
  for (const auto& [form, r] : solve_all(qp)) {
    INFO(form << " form");
    INFO("status " << qp_status_name(r.status) << " after " << r.iterations);
    CHECK(r.status == 2);
  }
}

TEST_CASE("an LP unbounded below is dual infeasible", "[qp][infeasible]") {
  // min -x0 - x1 s.t. x >= 0, x2 <= 3 (P = 0): the ray (1, 1, 0).
  QpInstance qp = small_qp({0, 0, 0}, {-1, -1, 0}, {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {0, 0, 1}}, {0, 0, 0, 3});
  for (const auto& [form, r] : solve_all(qp)) {
    INFO(form << " form");
    INFO("status " << qp_status_name(r.status) << " after " << r.iterations);
    CHECK(r.status == 3);
    // x is the ray: q'x < 0, Gx <= 0 (relative).
    double qx = -r.x[0] - r.x[1];
    CHECK(qx < 0);
    CHECK(-r.x[0] <= 1e-6 * -qx);
    CHECK(-r.x[1] <= 1e-6 * -qx);
  }
}

TEST_CASE("a QP flat along a free direction is dual infeasible", "[qp][infeasible]") {
  // P = diag(1, 0, 1), q = (0, -1, 0): x1 free with a linear descent.
  QpInstance qp = small_qp({1, 0, 1}, {0, -1, 0}, {{1, 0, 0}, {0, 0, 1}}, {1, 1});
  for (const auto& [form, r] : solve_all(qp)) {
    INFO(form << " form");
    INFO("status " << qp_status_name(r.status) << " after " << r.iterations);
    CHECK(r.status == 3);
  }
}

TEST_CASE("an SCP-like QP with an impossible bound is primal infeasible", "[qp][infeasible]") {
  ScpLikeSize size;
  size.points = 8;
  size.obstacles = 4;
  size.coupling_rows = 16;
  size.slacks = 16;
  size.bound_rows = 64;  // two singleton rows per point unknown
  QpPattern pattern = scp_like_pattern(size);
  KnownOptimumQp k = make_known_optimum_qp(pattern, 7, false);
  // Singleton rows on the same variable with opposite signs: x <= u and -x <= -(u + 1).
  std::vector<int> singleton_value_index;
  std::vector<int> count(pattern.m, 0);
  for (int r : pattern.G.rowind) count[r]++;
  int first = -1, second = -1, var = -1;
  for (int j = 0; j < pattern.n && second < 0; ++j)
    for (int t = pattern.G.colptr[j]; t < pattern.G.colptr[j + 1]; ++t)
      if (count[pattern.G.rowind[t]] == 1) {
        if (first < 0) { first = t; var = j; }
        else if (j == var) { second = t; break; }
      }
  REQUIRE(second >= 0);
  k.qp.G[first] = 1.0;
  k.qp.h[pattern.G.rowind[first]] = 1.0;
  k.qp.G[second] = -1.0;
  k.qp.h[pattern.G.rowind[second]] = -2.0;
  for (const auto& [form, r] : solve_all(k.qp)) {
    INFO(form << " form");
    INFO("status " << qp_status_name(r.status) << " after " << r.iterations);
    CHECK(r.status == 2);
  }
}

// Issue 12, item 4: a row of G whose values are all 0 (an idle row) is skipped
// by the loops over G; the optimum is that of the QP without the row, and the
// row comes back solved exactly (s = h, z = 0). A zero row with h < 0 is still
// a contradiction the certificate finds.
TEST_CASE("idle rows are skipped and returned solved exactly", "[qp][infeasible][idle]") {
  ScpLikeSize size;
  size.points = 8;
  size.obstacles = 4;
  size.coupling_rows = 16;
  size.slacks = 16;
  size.bound_rows = 64;
  const QpPattern pattern = scp_like_pattern(size);
  const KnownOptimumQp k = make_known_optimum_qp(pattern, 11, false);
  // Rows inactive at the known optimum (z = 0, slack > 0.1): zeroing them
  // (h = 1) leaves the optimum where it is.
  std::vector<double> gx(pattern.m, 0.0);
  for (int j = 0; j < pattern.n; ++j)
    for (int t = pattern.G.colptr[j]; t < pattern.G.colptr[j + 1]; ++t)
      gx[pattern.G.rowind[t]] += k.qp.G[t] * k.x[j];
  std::vector<int> idle;
  for (int r = 0; r < pattern.m && idle.size() < 12; ++r)
    if (k.z[r] == 0.0 && k.qp.h[r] - gx[r] > 0.1) idle.push_back(r);
  REQUIRE(idle.size() >= 4);
  QpInstance zeroed = k.qp, contradiction = k.qp;
  for (int j = 0; j < pattern.n; ++j)
    for (int t = pattern.G.colptr[j]; t < pattern.G.colptr[j + 1]; ++t)
      for (int r : idle)
        if (pattern.G.rowind[t] == r) zeroed.G[t] = contradiction.G[t] = 0.0;
  for (int r : idle) zeroed.h[r] = contradiction.h[r] = 1.0;
  contradiction.h[idle[0]] = -1.0;  // 0 <= -1
  for (const NamedKktForm& form : kkt_forms()) {
    INFO(form.name << " form");
    fs::path dir = make_temp_dir("trajgen-test-idle");
    CompiledQpSolver solver(pattern, dir, form.options);
    const auto runs = solver.run({k.qp, zeroed, contradiction});
    fs::remove_all(dir);
    const QpRunResult &whole = runs.at(0), &r = runs.at(1), &c = runs.at(2);
    REQUIRE(whole.status == 0);
    REQUIRE(r.status == 0);
    CHECK(std::abs(r.objective - whole.objective) <= 1e-7 * (1.0 + std::abs(whole.objective)));
    // The answer is an optimum of the whole QP: the same objective, and the
    // zeroed rows (inactive there) hold at it (x itself is not unique here).
    std::vector<double> gx2(pattern.m, 0.0);
    for (int j = 0; j < pattern.n; ++j)
      for (int t = pattern.G.colptr[j]; t < pattern.G.colptr[j + 1]; ++t)
        gx2[pattern.G.rowind[t]] += k.qp.G[t] * r.x[j];
    for (int row : idle) CHECK(gx2[row] <= k.qp.h[row] + 1e-6);
    for (int row : idle) {
      CHECK(r.s[row] == 1.0);
      CHECK(r.z[row] == 0.0);
    }
    CHECK(c.status == 2);
    CHECK(c.z[idle[0]] > 0.0);
  }
}
