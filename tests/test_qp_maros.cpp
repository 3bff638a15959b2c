// Every Maros-Meszaros instance of reference.csv solved by a solver emitted
// for its own sparsity, compared with the published optimum.
#include <catch2/catch.hpp>
#include "test_qp_data.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/qps_reader.hpp"
#include "test_qp_forms.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

TEST_CASE("Maros-Meszaros instances reach the reference objective", "[qp][maros]") {
  const fs::path data = maros_meszaros_dir();
  INFO("Maros-Meszaros data: " << data.string());
  auto refs = maros_references(data);
  REQUIRE(refs.size() >= 20);
  fs::path root = make_temp_dir("trajgen-test-maros");
  // The tolerance of `trajgen qp`: HS268's objective is a difference of
  // terms ~1.4e4, so 1e-6 absolute needs a gap of ~1e-11 relative.
  EmitOptions base;
  base.tolerance = 1e-12;
  for (const NamedKktForm& form : kkt_forms(base)) {
    int passed = 0;
    for (const MarosReference& ref : refs) {
      QpInstance qp = read_qps_file((data / (ref.name + ".SIF")).string());
      fs::path dir = root / ref.name;  // removed after each solve
      CompiledQpSolver solver(qp.pattern, dir, form.options);
      QpRunResult r = solver.run({qp}).at(0);
      double objective = r.objective + qp.objective_constant;
      // HS268's published optimum (5.7e-7) is not exact; its true optimum is 0.
      double tolerance = std::abs(ref.objective) < 1e-5 ? 1e-6 : 1e-6 * std::abs(ref.objective);
      INFO(fmt::format("{} form, {}: status {} after {} iterations, objective {:.10g} vs {:.10g}, pres {:.2e} dres {:.2e}",
                       form.name, ref.name, qp_status_name(r.status), r.iterations, objective, ref.objective,
                       r.primal_residual, r.dual_residual));
      std::printf("%-12s %-9s n=%3d p=%3d m=%4d dim=%4d %-16s it=%2d obj=%.10g ref=%.10g rel=%.1e t=%.0fus\n",
                  form.name.c_str(), ref.name.c_str(), qp.pattern.n, qp.pattern.p, qp.pattern.m,
                  solver.report().factor_dim, qp_status_name(r.status).c_str(), r.iterations, objective,
                  ref.objective, std::abs(objective - ref.objective) / std::max(1.0, std::abs(ref.objective)),
                  r.solve_time_s * 1e6);
      CHECK(r.status == 0);
      CHECK(std::abs(objective - ref.objective) <= tolerance);
      if (r.status == 0 && std::abs(objective - ref.objective) <= tolerance) ++passed;
      fs::remove_all(dir);
    }
    std::printf("Maros-Meszaros, %s form: %d of %zu instances within tolerance\n", form.name.c_str(), passed,
                refs.size());
  }
  fs::remove_all(root);
}
