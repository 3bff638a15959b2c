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
