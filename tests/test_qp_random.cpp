// Random QPs with the SCP subproblem's structure and a known optimum: the
// emitted solver must find that optimum's objective to 1e-8 relative, and
// its x, y, z, s must satisfy the KKT conditions checked here independently.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_forms.hpp"
#include "test_qp_kkt.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

void check_family(const ScpLikeSize& size, int count, std::uint64_t seed0, const NamedKktForm& form) {
  QpPattern pattern = scp_like_pattern(size);
  fs::path dir = make_temp_dir("trajgen-test-random");
  CompiledQpSolver solver(pattern, dir, form.options);
  std::vector<KnownOptimumQp> known;
  std::vector<QpInstance> instances;
  for (int k = 0; k < count; ++k) {
    known.push_back(make_known_optimum_qp(pattern, seed0 + k, k % 2 == 1));
    instances.push_back(known.back().qp);
  }
  std::vector<QpRunResult> results = solver.run(instances);
  REQUIRE(results.size() == known.size());
  int worst_iterations = 0;
  for (int k = 0; k < count; ++k) {
    const QpRunResult& r = results[k];
    KktResiduals res = kkt_residuals(known[k].qp, r);
    INFO(fmt::format("{} form, QP {} (seed {}, {}): status {} it {} objective {:.15g} known {:.15g}; KKT: stat {:.1e} eq {:.1e} "
                     "ineq {:.1e} compl {:.1e} min z {:.1e} (scale {:.1e})",
                     form.name, k, seed0 + k, k % 2 ? "badly scaled" : "well scaled", qp_status_name(r.status), r.iterations,
                     r.objective, known[k].objective, res.stationarity, res.equality, res.inequality,
                     res.complementarity, res.min_z, res.scale));
    CHECK(r.status == 0);
    CHECK(std::abs(r.objective - known[k].objective) <= 1e-8 * std::max(1.0, std::abs(known[k].objective)));
    CHECK(res.stationarity <= 1e-7 * res.scale);
    CHECK(res.equality <= 1e-8 * res.scale);
    CHECK(res.inequality <= 1e-8 * res.scale);
    CHECK(res.complementarity <= 1e-6 * res.scale);
    CHECK(res.min_z >= 0.0);
    worst_iterations = std::max(worst_iterations, r.iterations);
  }
  // Timing for the record (not asserted: the machine is shared).
  std::vector<QpInstance> timed(instances.begin(), instances.begin() + std::min(count, 4));
  std::vector<double> times;
  for (const QpRunResult& r : solver.run(timed, 11)) times.push_back(r.solve_time_s);
  std::sort(times.begin(), times.end());
  std::printf("%s form (factored dim %d), SCP-like n=%d p=%d m=%d: %d QPs, at most %d iterations; median solve %.0f us; workspace %lld B;"
              " compile %.2f s; nnz(L) %lld\n",
              form.name.c_str(), solver.report().factor_dim, pattern.n, pattern.p, pattern.m, count, worst_iterations, times[times.size() / 2] * 1e6,
              solver.workspace_bytes(), solver.compile_seconds(), solver.report().l_nnz);
  fs::remove_all(dir);
}

}  // namespace

TEST_CASE("SCP-like random QPs (inequalities only) reach the known optimum", "[qp][random]") {
  for (const NamedKktForm& form : kkt_forms()) check_family(ScpLikeSize{}, 30, 1000, form);
}

TEST_CASE("SCP-like random QPs with equalities reach the known optimum", "[qp][random]") {
  const ScpLikeSize size = small_scp_size_with_equalities();
  for (const NamedKktForm& form : kkt_forms()) check_family(size, 20, 2000, form);
}
