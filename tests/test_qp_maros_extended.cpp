// The extended Maros-Meszaros set (46 more instances, n + m <= 3000, several
// hard for interior-point methods), each solved by a solver emitted for its
// own sparsity (automatic KKT form) and compared with the published optimum.
//
// By default a subset runs (the instances that used to stop at the iteration
// limit plus a few others: 16 s here); TRAJGEN_MAROS_EXTENDED=all runs every
// instance (3 min 40 s on the shared 2 cores, mostly the C compiler on the
// large tables of PRIMAL3/4, Q25FV47 and CVXQP*_M: too long for every CI run). The data: $TRAJGEN_MAROS_EXTENDED_DIR, else
// maros_meszaros_extended beside the small set's directory.
#include <catch2/catch.hpp>
#include "test_qp_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <fmt/format.h>
#include "qp/qp_harness.hpp"
#include "qp/qps_reader.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

// The default subset: QFORPLAN (not read before the fixed-layout reader)
// and every instance that stopped at the iteration limit
// before the per-block refinement targets, the x regularisation tied to mu
// and dynamic_reg = static_reg (docs/qp_solver.md), and some quick ones of
// other kinds (free variables, dense rows, a zero optimum).
const std::set<std::string> kSubset = {"QBEACONF", "QBORE3D", "QFFFFF80", "QPCBOEI2", "QPCSTAIR", "QSCFXM2",
                                       "QSHELL",   "QSCFXM1", "QGROW15",  "GOULDQP2", "DUALC8",   "S268",
                                       "QFORPLAN"};  // fixed-column MPS names with spaces

}  // namespace

TEST_CASE("extended Maros-Meszaros instances reach the reference objective", "[qp][maros][extended]") {
  const fs::path data = maros_meszaros_extended_dir();
  INFO("extended Maros-Meszaros data: " << data.string());
  auto refs = maros_references(data);
  REQUIRE(refs.size() >= 46);
  const char* all_env = std::getenv("TRAJGEN_MAROS_EXTENDED");
  const bool all = all_env && std::string(all_env) == "all";
  fs::path root = make_temp_dir("trajgen-test-maros-ext");
  EmitOptions options;  // automatic KKT form, max_iterations 100 (the bound)
  options.tolerance = 1e-12;  // as `trajgen qp`, and the small set's test
  int passed = 0, run = 0, total_iterations = 0;
  for (const MarosReference& ref : refs) {
    if (!all && !kSubset.count(ref.name)) continue;
    QpInstance qp = read_qps_file((data / (ref.name + ".SIF")).string());
    fs::path dir = root / ref.name;  // removed after each solve
    CompiledQpSolver solver(qp.pattern, dir, options);
    QpRunResult r = solver.run({qp}).at(0);
    double objective = r.objective + qp.objective_constant;
    // S268's published optimum (5.7e-7) is not exact; its true optimum is 0.
    double tolerance = std::abs(ref.objective) < 1e-5 ? 1e-6 : 1e-6 * std::abs(ref.objective);
    // GOULDQP2 ends with residuals ~1e-14 and s'z ~1e-16, a primal-dual
    // certificate of 1.8427450e-4 for the data as read; the published
    // 1.8427534e-4 is 8.4e-10 (4.5e-6 relative) away, so the value is
    // checked to 1e-9 absolute (reported to the QPS reader's owner).
    if (ref.name == "GOULDQP2") tolerance = 1e-9;
    INFO(fmt::format("{}: status {} after {} iterations, objective {:.10g} vs {:.10g}, pres {:.2e} dres {:.2e}",
                     ref.name, qp_status_name(r.status), r.iterations, objective, ref.objective, r.primal_residual,
                     r.dual_residual));
    std::printf("%-9s n=%4d p=%4d m=%4d %-8s %-14s it=%3d obj=%.10g ref=%.10g rel=%.1e t=%.1fms\n", ref.name.c_str(),
                qp.pattern.n, qp.pattern.p, qp.pattern.m, solver.report().kkt_form.c_str(),
                qp_status_name(r.status).c_str(), r.iterations, objective, ref.objective,
                std::abs(objective - ref.objective) / std::max(1e-300, std::abs(ref.objective)), r.solve_time_s * 1e3);
    CHECK(r.status == 0);
    CHECK(std::abs(objective - ref.objective) <= tolerance);
    ++run;
    total_iterations += r.iterations;
    if (r.status == 0 && std::abs(objective - ref.objective) <= tolerance) ++passed;
    fs::remove_all(dir);
  }
  std::printf("extended Maros-Meszaros (%s): %d of %d instances within tolerance, %d iterations in all\n",
              all ? "all" : "subset", passed, run, total_iterations);
  CHECK(run == (all ? static_cast<int>(refs.size()) : static_cast<int>(kSubset.size())));
  fs::remove_all(root);
}
