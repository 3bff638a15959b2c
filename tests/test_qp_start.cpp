// The initial point must not inherit the size of far-away inactive rows.
// The SCP subproblems have many rows whose slack h - Gx is large at the
// optimum (far obstacles, loose trust-region boxes): CVXOPT's start sets
// z = s there, so the starting gap grows with those slacks and the
// interior-point method spends iterations bringing z back to 0. Moving the
// inactive rows of a known-optimum QP further away (h += 30 (1 + |h|))
// leaves its optimum unchanged; the iteration count must stay about the same.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_forms.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

// h - Gx at x: the slack of every row of G.
std::vector<double> row_slacks(const QpInstance& qp, const std::vector<double>& x) {
  const QpPattern& p = qp.pattern;
  std::vector<double> slack(qp.h);
  for (int j = 0; j < p.n; ++j)
    for (int t = p.G.colptr[j]; t < p.G.colptr[j + 1]; ++t) slack[p.G.rowind[t]] -= qp.G[t] * x[j];
  return slack;
}

}  // namespace

TEST_CASE("far inactive rows cost no extra interior-point iterations", "[qp][start]") {
  const ScpLikeSize size = small_scp_size_with_equalities();
  const QpPattern pattern = scp_like_pattern(size);
  fs::path dir = make_temp_dir("trajgen-test-start");
  // The start is the same code in every KKT form: the full form suffices.
  EmitOptions options;
  options.kkt_form = KktForm::full;
  CompiledQpSolver solver(pattern, dir, options);

  std::vector<QpInstance> near, far;
  std::vector<double> objectives;
  int moved = 0;
  for (int k = 0; k < 12; ++k) {
    KnownOptimumQp known = make_known_optimum_qp(pattern, 3000 + k, k % 2 == 1);
    near.push_back(known.qp);
    const std::vector<double> slack = row_slacks(known.qp, known.x);
    QpInstance moved_away = known.qp;
    for (int i = 0; i < pattern.m; ++i)
      if (known.z[i] == 0.0 && slack[i] > 0.0) {  // inactive at the optimum: moving it keeps the optimum
        moved_away.h[i] += 3e1 * (1.0 + std::abs(moved_away.h[i]));
        ++moved;
      }
    far.push_back(moved_away);
    objectives.push_back(known.objective);
  }
  REQUIRE(moved > 0);
  const std::vector<QpRunResult> near_results = solver.run(near), far_results = solver.run(far);
  int near_total = 0, far_total = 0;
  for (size_t k = 0; k < near.size(); ++k) {
    const QpRunResult &a = near_results[k], &b = far_results[k];
    INFO(fmt::format("QP {}: near status {} it {}, far status {} it {}; objectives {:.15g} {:.15g} known {:.15g}", k,
                     qp_status_name(a.status), a.iterations, qp_status_name(b.status), b.iterations, a.objective,
                     b.objective, objectives[k]));
    CHECK(a.status == 0);
    CHECK(b.status == 0);
    CHECK(std::abs(b.objective - objectives[k]) <= 1e-8 * std::max(1.0, std::abs(objectives[k])));
    near_total += a.iterations;
    far_total += b.iterations;
  }
  std::printf("start: %zu QPs, %d rows moved far; iterations near %d, far %d\n", near.size(), moved, near_total,
              far_total);
  // Measured (docs/qp_solver.md): CVXOPT's start (z = s, shifted) needed 44 %
  // more iterations here (169 -> 243), the ECOS/Mehrotra start 16 % (165 -> 191).
  CHECK(far_total <= near_total * 5 / 4);
  fs::remove_all(dir);
}
