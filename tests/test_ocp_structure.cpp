// The OCP's SCP subproblem structure (generator/ocp/ocp_structure.hpp):
// sizes, the columns of every defect and control row from the formulas of
// docs/ocp.md, and the emitted solver on that pattern finding known optima.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <fmt/format.h>
#include "ocp/ocp_structure.hpp"
#include "qp/qp_harness.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_kkt.hpp"

using namespace trajgen;
using namespace trajgen::ocp;

namespace {

OcpSpec paper_spec(int n, int slots) {
  OcpSpec s;
  s.name = "ocp_test";
  s.nodes = n;
  s.obstacle_slots = slots;
  return s;
}

// Columns of row r of a CSC pattern.
std::set<int> row_columns(const CscPattern& a, int r) {
  std::set<int> cols;
  for (int j = 0; j < a.cols; ++j)
    for (int t = a.colptr[j]; t < a.colptr[j + 1]; ++t)
      if (a.rowind[t] == r) cols.insert(j);
  return cols;
}

}  // namespace

TEST_CASE("the OCP subproblem has the documented sizes") {
  for (auto [n, k] : {std::pair{30, 4}, std::pair{8, 2}, std::pair{4, 0}}) {
    const LglGrid grid = lgl_grid(n);
    const OcpStructure s = build_ocp_structure(paper_spec(n, k), grid);
    const int nodes = n + 1;
    INFO("N " << n << " K " << k);
    CHECK(s.pattern.n == 9 * nodes + 1 + 12 * nodes + n + nodes);
    CHECK(s.pattern.p == 6 * nodes + 9);
    CHECK(s.pattern.m == n * k + 6 * nodes + (12 * nodes + n + nodes) + 2 * (9 * nodes + 1));
    CHECK(s.pattern.P.nnz() == s.pattern.n + 3 * nodes);
    CHECK(s.pattern.A.cols == s.pattern.n);
    CHECK(s.pattern.G.rows == s.pattern.m);
  }
}

TEST_CASE("every defect row couples its state over all nodes, the node's own unknowns and t_f") {
  const int n = 8;
  const LglGrid grid = lgl_grid(n);
  const OcpStructure s = build_ocp_structure(paper_spec(n, 3), grid);
  // f's node-local unknowns (Eq. 8), written out again here
  const std::vector<std::vector<int>> local = {{3, 4, 5}, {3, 4, 5}, {3, 4}, {6}, {7}, {8}};
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k < 6; ++k) {
      std::set<int> expected;
      for (int j = 0; j <= n; ++j)
        if (j != i || i == 0 || i == n) expected.insert(9 * j + k);  // D_ii = 0 but at the ends
      for (int l : local[k]) expected.insert(9 * i + l);
      expected.insert(s.final_time);
      expected.insert(s.nu_plus + 6 * i + k);
      expected.insert(s.nu_minus + 6 * i + k);
      INFO("node " << i << " state " << k);
      CHECK(row_columns(s.pattern.A, s.row_defect + 6 * i + k) == expected);
    }
  // the boundary rows: X_0 and the goal position
  for (int k = 0; k < 6; ++k) CHECK(row_columns(s.pattern.A, s.row_start + k) == std::set<int>{k});
  for (int c = 0; c < 3; ++c) CHECK(row_columns(s.pattern.A, s.row_goal + c) == std::set<int>{9 * n + c});
  // a clearance row: the node's position, t_f, its slack; node 1's first slot
  CHECK(row_columns(s.pattern.G, s.row_clearance) == std::set<int>{9, 10, 11, s.final_time, s.slack_clearance});
  // an exact-thrust row sees v, gamma and all three controls
  CHECK(row_columns(s.pattern.G, s.row_control + 6 * 2 + 1) ==
        std::set<int>{9 * 2 + 3, 9 * 2 + 4, 9 * 2 + 6, 9 * 2 + 7, 9 * 2 + 8, s.slack_control + 2});
}

TEST_CASE("the emitted solver finds known optima on the OCP's pattern (N = 30, K = 4)") {
  const OcpStructure s = build_ocp_structure(paper_spec(30, 4), lgl_grid(30));
  const auto dir = make_temp_dir("trajgen-test-ocp-structure");
  CompiledQpSolver solver(s.pattern, dir, EmitOptions{});
  const FactorReport& rep = solver.report();
  INFO(fmt::format("form {}, factor dim {}, nnz(L) {}, {} flops per factorisation", rep.kkt_form, rep.factor_dim,
                   rep.l_nnz, rep.factor_flops));
  std::vector<KnownOptimumQp> known;
  std::vector<QpInstance> instances;
  for (int k = 0; k < 4; ++k) {
    known.push_back(make_known_optimum_qp(s.pattern, 1100 + k, k % 2 == 1));
    instances.push_back(known.back().qp);
  }
  const std::vector<QpRunResult> results = solver.run(instances);
  REQUIRE(results.size() == known.size());
  // The optimum is not unique (P is only semidefinite on this pattern), so
  // the answer is judged by its objective and the KKT conditions.
  for (size_t k = 0; k < known.size(); ++k) {
    const KktResiduals res = kkt_residuals(known[k].qp, results[k]);
    INFO(fmt::format("QP {}: status {} it {} objective {:.15g} known {:.15g}; KKT stat {:.1e} eq {:.1e} ineq {:.1e} "
                     "compl {:.1e} min z {:.1e} (scale {:.1e})",
                     k, qp_status_name(results[k].status), results[k].iterations, results[k].objective,
                     known[k].objective, res.stationarity, res.equality, res.inequality, res.complementarity,
                     res.min_z, res.scale));
    CHECK(results[k].status == 0);
    CHECK(std::abs(results[k].objective - known[k].objective) <= 1e-8 * std::max(1.0, std::abs(known[k].objective)));
    CHECK(res.stationarity <= 1e-7 * res.scale);
    CHECK(res.equality <= 1e-8 * res.scale);
    CHECK(res.inequality <= 1e-8 * res.scale);
    CHECK(res.complementarity <= 1e-7 * res.scale);
    CHECK(res.min_z >= 0.0);
  }
}
