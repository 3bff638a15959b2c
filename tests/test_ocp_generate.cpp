// The OCP's generated folder (generator/ocp/generate_ocp.hpp): every
// position table entry points at its (row, column) of the CSC pattern and
// the tables cover every entry once; the emitted C compiles strictly (gcc,
// clang, cppcheck); the tables and the LGL literals a C program reads are
// the structure's and lgl_grid's to the bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "ocp/generate_ocp.hpp"
#include "ocp/lgl.hpp"
#include "ocp/ocp_structure.hpp"
#include "spec/ocp_spec.hpp"
#include "test_cli_support.hpp"

namespace fs = std::filesystem;
using namespace trajgen;
using namespace trajgen::ocp;

namespace {

std::string source(const std::string& rel) { return std::string(TRAJGEN_SOURCE_DIR) + "/" + rel; }

using cli_test::Run;
using cli_test::sh;
bool have(const std::string& tool) { return sh("command -v " + tool + " >/dev/null").exit_code == 0; }

fs::path scratch(const std::string& name) { return cli_test::scratch_dir("ocpgen", name); }

OcpSpec spec_of(int n, int slots) {
  OcpSpec s;
  s.name = "ocp_test";
  s.nodes = n;
  s.obstacle_slots = slots;
  return s;
}

// The column holding value position pos of a CSC matrix.
int column_of(const CscPattern& a, int pos) {
  const auto it = std::upper_bound(a.colptr.begin(), a.colptr.end(), pos);
  return static_cast<int>(it - a.colptr.begin()) - 1;
}

// Checks the entry at position pos is (row, col) of a and marks it used.
void expect_entry(const CscPattern& a, std::vector<int>& uses, int pos, int row, int col) {
  INFO("position " << pos << " expected (" << row << ", " << col << ")");
  REQUIRE(pos >= 0);
  REQUIRE(pos < a.nnz());
  CHECK(a.rowind[pos] == row);
  CHECK(column_of(a, pos) == col);
  ++uses[pos];
}

// f_k's node-local unknowns (Eq. 8) and control row r's, written out again.
const std::vector<std::vector<int>> kDynamics = {{3, 4, 5}, {3, 4, 5}, {3, 4}, {6}, {7}, {8}};
bool in(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }
std::vector<int> control_unknowns(int r) {
  if (r < 2) return {3, 4, 6, 7, 8};
  if (r < 4) return {3, 4, 7};
  return {4, 8};
}

}  // namespace

TEST_CASE("every OCP layout position is its entry's (row, column), every entry in one table") {
  for (auto [n, k] : {std::pair{30, 4}, std::pair{8, 2}, std::pair{4, 0}, std::pair{5, 1}}) {
    INFO("N " << n << " K " << k);
    const LglGrid grid = lgl_grid(n);
    const OcpStructure s = build_ocp_structure(spec_of(n, k), grid);
    const int nodes = n + 1;
    const int nvar = 9 * nodes + 1 + 12 * nodes + n + nodes;
    const int tf = 9 * nodes;
    const int nu_plus = tf + 1, nu_minus = nu_plus + 6 * nodes;
    const int slack_clear = nu_minus + 6 * nodes, slack_ctrl = slack_clear + n;
    const QpPattern& q = s.pattern;
    REQUIRE(q.n == nvar);
    std::vector<int> a_uses(q.A.nnz()), g_uses(q.G.nnz()), p_uses(q.P.nnz());

    // A: defects, row 6 i + k.
    REQUIRE(s.defect_d_pos.size() == static_cast<size_t>(nodes * nodes * 6));
    for (int i = 0; i < nodes; ++i)
      for (int j = 0; j < nodes; ++j)
        for (int c = 0; c < 6; ++c) {
          const int pos = s.defect_d_pos[(i * nodes + j) * 6 + c];
          if (grid.D(i, j) == 0.0)
            CHECK(pos == -1);
          else
            expect_entry(q.A, a_uses, pos, 6 * i + c, 9 * j + c);
        }
    REQUIRE(s.defect_local_pos.size() == static_cast<size_t>(nodes * 6 * 9));
    for (int i = 0; i < nodes; ++i)
      for (int c = 0; c < 6; ++c) {
        for (int l = 0; l < 9; ++l) {
          const int pos = s.defect_local_pos[(i * 6 + c) * 9 + l];
          if (in(kDynamics[c], l))
            expect_entry(q.A, a_uses, pos, 6 * i + c, 9 * i + l);
          else
            CHECK(pos == -1);
        }
        expect_entry(q.A, a_uses, s.defect_tf_pos[6 * i + c], 6 * i + c, tf);
        expect_entry(q.A, a_uses, s.defect_nu_plus_pos[6 * i + c], 6 * i + c, nu_plus + 6 * i + c);
        expect_entry(q.A, a_uses, s.defect_nu_minus_pos[6 * i + c], 6 * i + c, nu_minus + 6 * i + c);
      }
    for (int c = 0; c < 6; ++c) expect_entry(q.A, a_uses, s.start_pos[c], 6 * nodes + c, c);
    for (int c = 0; c < 3; ++c) expect_entry(q.A, a_uses, s.goal_pos[c], 6 * nodes + 6 + c, 9 * n + c);

    // G: clearance (nodes 1..N), control, slacks, bounds.
    REQUIRE(s.clearance_pos.size() == static_cast<size_t>(n * k * 5));
    for (int i = 1; i <= n; ++i)
      for (int slot = 0; slot < k; ++slot) {
        const int row = (i - 1) * k + slot;
        const int* e = &s.clearance_pos[static_cast<size_t>(row) * 5];
        for (int c = 0; c < 3; ++c) expect_entry(q.G, g_uses, e[c], row, 9 * i + c);
        expect_entry(q.G, g_uses, e[3], row, tf);
        expect_entry(q.G, g_uses, e[4], row, slack_clear + i - 1);
      }
    const int row_control = n * k;
    REQUIRE(s.control_pos.size() == static_cast<size_t>(nodes * 6 * 10));
    for (int i = 0; i < nodes; ++i)
      for (int r = 0; r < 6; ++r) {
        const int row = row_control + 6 * i + r;
        const int* e = &s.control_pos[static_cast<size_t>(6 * i + r) * 10];
        for (int l = 0; l < 9; ++l)
          if (in(control_unknowns(r), l))
            expect_entry(q.G, g_uses, e[l], row, 9 * i + l);
          else
            CHECK(e[l] == -1);
        expect_entry(q.G, g_uses, e[9], row, slack_ctrl + i);
      }
    const int row_slack = row_control + 6 * nodes, slacks = nvar - nu_plus;
    REQUIRE(s.slack_pos.size() == static_cast<size_t>(slacks));
    for (int e = 0; e < slacks; ++e) expect_entry(q.G, g_uses, s.slack_pos[e], row_slack + e, nu_plus + e);
    const int primary = 9 * nodes + 1;
    for (int j = 0; j < primary; ++j) {
      expect_entry(q.G, g_uses, s.lower_pos[j], row_slack + slacks + j, j);
      expect_entry(q.G, g_uses, s.upper_pos[j], row_slack + slacks + primary + j, j);
    }

    // P: the diagonal and the position blocks (upper triangle).
    for (int j = 0; j < nvar; ++j) expect_entry(q.P, p_uses, s.p_diag_pos[j], j, j);
    for (int i = 0; i < nodes; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const int pos = s.p_block_pos[(i * 3 + a) * 3 + b];
          const int lo = std::min(a, b), hi = std::max(a, b);
          INFO("block of node " << i << " (" << a << ", " << b << ")");
          CHECK(pos == s.p_block_pos[(i * 3 + b) * 3 + a]);
          CHECK(q.P.rowind[pos] == 9 * i + lo);
          CHECK(column_of(q.P, pos) == 9 * i + hi);
          if (a < b) ++p_uses[pos];
        }

    // Every entry of A, G and P written through exactly one table slot.
    for (const auto* uses : {&a_uses, &g_uses, &p_uses})
      CHECK(std::all_of(uses->begin(), uses->end(), [](int u) { return u == 1; }));
  }
}

TEST_CASE("the OCP folder compiles strictly and a C program reads the generator's tables and LGL doubles") {
  const OcpSpec spec = load_ocp_spec(source("problems/ocp_n30.json"));
  const fs::path dir = scratch("c");
  const fs::path gen = dir / spec.name;
  generate_ocp(spec, gen);
  // The folder and the OCP's spec-dependent runtime (runtime/ocp/).
  const std::string sources = " " + (gen / "tg_qp.c").string() + " " + (gen / "tg_ocp_layout.c").string() + " " +
                              source("runtime/ocp/tg_ocp_scp.c");
  const std::string inc = " -I" + source("runtime") + " -I" + source("runtime/ocp") + " -I" + gen.string() + " ";
  for (const std::string cc : {"gcc", "clang"}) {
    if (!have(cc)) {
      WARN(cc << " not installed: skipped");
      continue;
    }
    const Run r = sh("cd " + dir.string() + " && " + cc + " -std=c99 -Wall -Wextra -Wpedantic -Werror -O1 -c" + inc +
                     sources);
    INFO(cc << "\n" << r.output);
    CHECK(r.exit_code == 0);
  }
  // Like every runtime source, tg_ocp_scp.c refuses -ffast-math.
  {
    const Run r = sh("cd " + dir.string() + " && cc -std=c99 -ffast-math -c" + inc + source("runtime/ocp/tg_ocp_scp.c"));
    INFO(r.output);
    CHECK(r.exit_code != 0);
    CHECK(r.output.find("fast-math") != std::string::npos);
  }
  if (have("cppcheck")) {
    const Run r = sh("cppcheck --quiet --error-exitcode=1 --std=c99 --enable=warning,portability,performance "
                     "--suppress=missingIncludeSystem" + inc + sources);
    INFO(r.output);
    CHECK(r.exit_code == 0);
  } else {
    WARN("cppcheck not installed: skipped");
  }

  // A C program prints the grid (hex floats: exact) and every table.
  std::ofstream(dir / "driver.c") << R"(#include <stdio.h>
#include "tg_ocp_layout.h"
#include "trajgen_ocp_solver.h"
static void table(const tg_ocp_layout_pos_t *t, int count) {
  int i;
  printf("%d\n", count);
  for (i = 0; i < count; ++i) printf("%d\n", (int)t[i]);
}
int main(void) {
  const tg_lgl_grid *g = &ocp_n30_ocp_lgl_grid; /* the public header's name */
  int i, nodes = g->n + 1;
  printf("%d %d %d\n", g->n, TG_OCP_N, OCP_N30_NODES);
  for (i = 0; i < nodes; ++i) printf("%a %a\n", g->tau[i], g->w[i]);
  for (i = 0; i < nodes * nodes; ++i) printf("%a\n", g->d[i]);
  table(tg_ocp_layout_defect_d_pos, TG_OCP_NODES * TG_OCP_NODES * 6);
  table(tg_ocp_layout_defect_local_pos, TG_OCP_NODES * 6 * TG_OCP_NODE_UNKNOWNS);
  table(tg_ocp_layout_defect_tf_pos, TG_OCP_NODES * 6);
  table(tg_ocp_layout_defect_nu_plus_pos, TG_OCP_NODES * 6);
  table(tg_ocp_layout_defect_nu_minus_pos, TG_OCP_NODES * 6);
  table(tg_ocp_layout_start_pos, 6);
  table(tg_ocp_layout_goal_pos, 3);
  table(tg_ocp_layout_clearance_pos, TG_OCP_N * TG_OCP_SLOTS * TG_OCP_CLEARANCE_LOCALS);
  table(tg_ocp_layout_control_pos, TG_OCP_NODES * TG_OCP_CONTROL_ROWS * TG_OCP_CONTROL_LOCALS);
  table(tg_ocp_layout_slack_pos, TG_OCP_N_SLACKS);
  table(tg_ocp_layout_lower_pos, TG_OCP_N_PRIMARY);
  table(tg_ocp_layout_upper_pos, TG_OCP_N_PRIMARY);
  table(tg_ocp_layout_p_diag_pos, TG_OCP_NVAR);
  table(tg_ocp_layout_p_block_pos, TG_OCP_NODES * 9);
  return 0;
}
)";
  REQUIRE(spec.name == "ocp_n30");
  const Run build = sh("cd " + dir.string() + " && cc -std=c99 -Wall -Wextra -Wpedantic -Werror" + inc +
                       (gen / "tg_ocp_layout.c").string() + " driver.c -o driver");
  INFO(build.output);
  REQUIRE(build.exit_code == 0);
  const Run r = sh((dir / "driver").string());
  REQUIRE(r.exit_code == 0);
  std::istringstream in(r.output);
  const LglGrid grid = lgl_grid(spec.nodes);
  int n = 0, macro_n = 0, macro_nodes = 0;
  in >> n >> macro_n >> macro_nodes;
  CHECK(n == spec.nodes);
  CHECK(macro_n == spec.nodes);
  CHECK(macro_nodes == spec.nodes + 1);
  auto same_bits = [](const std::string& text, double expected) {
    const double got = std::strtod(text.c_str(), nullptr);
    return std::memcmp(&got, &expected, sizeof got) == 0;
  };
  int mismatches = 0;
  for (int i = 0; i <= n; ++i) {
    std::string tau, w;
    in >> tau >> w;
    mismatches += !same_bits(tau, grid.nodes[i]) + !same_bits(w, grid.weights[i]);
  }
  for (double expected : grid.d) {
    std::string d;
    in >> d;
    mismatches += !same_bits(d, expected);
  }
  CHECK(mismatches == 0);
  const OcpStructure s = build_ocp_structure(spec, grid);
  for (const std::vector<int>* t :
       {&s.defect_d_pos, &s.defect_local_pos, &s.defect_tf_pos, &s.defect_nu_plus_pos, &s.defect_nu_minus_pos,
        &s.start_pos, &s.goal_pos, &s.clearance_pos, &s.control_pos, &s.slack_pos, &s.lower_pos, &s.upper_pos,
        &s.p_diag_pos, &s.p_block_pos}) {
    size_t count = 0;
    in >> count;
    REQUIRE(count == t->size());
    std::vector<int> got(count);
    for (int& v : got) in >> v;
    CHECK(got == *t);
  }
  CHECK(in.good());
  fs::remove_all(dir);
}

TEST_CASE("the OCP report states the QP and the factor") {
  const OcpSpec spec = load_ocp_spec(source("problems/ocp_n30.json"));
  const fs::path dir = scratch("report");
  const OcpGenerateReport r = generate_ocp(spec, dir / "out");
  CHECK(r.n == 713);
  CHECK(r.p == 195);
  CHECK(r.m == 1299);
  CHECK(r.factor.factor_dim > 0);
  std::ifstream in(dir / "out" / "report.json");
  std::stringstream text;
  text << in.rdbuf();
  for (const char* field : {"\"kind\": \"ocp_lgl\"", "\"nodes\": 30", "\"n\": 713", "\"kkt_form\"", "\"factor_dim\"",
                            "\"l_nnz\"", "\"factor_flops\"", "\"workspace_bytes\""})
    CHECK(text.str().find(field) != std::string::npos);
  // A spec the validator refuses is refused here too, naming the field.
  OcpSpec bad = spec;
  bad.nodes = 1;
  CHECK_THROWS_WITH(generate_ocp(bad, dir / "bad"), Catch::Contains("nodes"));
  fs::remove_all(dir);
}
