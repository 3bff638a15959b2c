// Refinement targets per block: with inactive rows moved very far, r_c/z of
// those rows (~ their slacks) dwarfs the dual residual, and a target relative
// to the whole right-hand side was met by doing nothing; the dual residual
// then stalled at ~1e-4 and seed 3008 stopped at the iteration limit
// (docs/qp_solver.md, "Regularisation and refinement").
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_forms.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

TEST_CASE("very far inactive rows: the dual residual does not stall", "[qp][refine]") {
  const ScpLikeSize size = small_scp_size_with_equalities();
  const QpPattern pattern = scp_like_pattern(size);
  for (const NamedKktForm& form : kkt_forms()) {
    fs::path dir = make_temp_dir("trajgen-test-refine");
    CompiledQpSolver solver(pattern, dir, form.options);
    std::vector<QpInstance> far;
    std::vector<double> objectives;
    for (int k = 0; k < 12; ++k) {
      KnownOptimumQp known = make_known_optimum_qp(pattern, 3000 + k, k % 2 == 1);
      QpInstance moved = known.qp;
      for (int i = 0; i < pattern.m; ++i) {
        double slack = known.qp.h[i];
        for (int j = 0; j < pattern.n; ++j)
          for (int t = pattern.G.colptr[j]; t < pattern.G.colptr[j + 1]; ++t)
            if (pattern.G.rowind[t] == i) slack -= known.qp.G[t] * known.x[j];
        // Inactive at the optimum: moving the row keeps the optimum.
        if (known.z[i] == 0.0 && slack > 0.0) moved.h[i] += 1e3 * (1.0 + std::abs(moved.h[i]));
      }
      far.push_back(moved);
      objectives.push_back(known.objective);
    }
    const std::vector<QpRunResult> results = solver.run(far);
    int total = 0;
    for (size_t k = 0; k < far.size(); ++k) {
      const QpRunResult& r = results[k];
      INFO(fmt::format("{} form, seed {}: status {} after {} iterations, objective {:.15g} known {:.15g}, dres {:.2e}",
                       form.name, 3000 + k, qp_status_name(r.status), r.iterations, r.objective, objectives[k],
                       r.dual_residual));
      CHECK(r.status == 0);
      CHECK(std::abs(r.objective - objectives[k]) <= 1e-8 * std::max(1.0, std::abs(objectives[k])));
      total += r.iterations;
    }
    std::printf("refine, %s form: 12 QPs with rows moved 1e3 away, %d iterations in all\n", form.name.c_str(), total);
    fs::remove_all(dir);
  }
}
