// The screen's re-solve path (runtime/tg_scp.c, solve_screened; issue 12
// item 4): built with -DTG_SCREEN_FORCE_RESOLVE=1, the runtime treats every
// screened answer that left rows out as outside the QP's box, so each such
// solve is followed by the whole QP of the same step. The dumped QPs
// (--dump-qp, in solve order) are read back and judged from their numbers
// alone: the re-solved QP is the screened one with the left-out rows
// restored (same P, q, A, b, same other rows), every left-out row holds at
// the screened answer (the screen's proof, re-checked), and the trajectory
// still passes `trajgen check`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "test_cli_support.hpp"

namespace fs = std::filesystem;
using cli_test::Run;
using json = nlohmann::json;

namespace {

const std::string kSpec = std::string(TRAJGEN_SOURCE_DIR) + "/problems/ascent_n30.json";
const std::string kScenario = std::string(TRAJGEN_SOURCE_DIR) + "/problems/scenarios/example.json";

struct Qp {
  json raw;
  std::vector<std::vector<std::pair<int, double>>> rows;  // G by rows: (column, value)
};

Qp load(const fs::path& file) {
  Qp qp;
  std::ifstream in(file);
  in >> qp.raw;
  const json& G = qp.raw["G"];
  qp.rows.resize(qp.raw["m"].get<size_t>());
  const auto& colptr = G["colptr"];
  for (size_t j = 0; j + 1 < colptr.size(); ++j)
    for (int k = colptr[j].get<int>(); k < colptr[j + 1].get<int>(); ++k)
      qp.rows[G["rowind"][k].get<size_t>()].emplace_back(static_cast<int>(j), G["values"][k].get<double>());
  return qp;
}

bool all_zero(const std::vector<std::pair<int, double>>& row) {
  return std::all_of(row.begin(), row.end(), [](const auto& e) { return e.second == 0.0; });
}

// Rows of `whole` that `screened` left out: zero in screened, not in whole.
// Empty when the two differ anywhere else (then they are not such a pair).
std::vector<size_t> left_out_rows(const Qp& screened, const Qp& whole, bool* pair) {
  std::vector<size_t> out;
  *pair = false;
  for (const char* k : {"P", "q", "A", "b"})
    if (screened.raw[k] != whole.raw[k]) return out;
  if (screened.raw["G"]["colptr"] != whole.raw["G"]["colptr"] || screened.rows.size() != whole.rows.size())
    return out;
  for (size_t r = 0; r < whole.rows.size(); ++r) {
    const double hs = screened.raw["h"][r].get<double>(), hw = whole.raw["h"][r].get<double>();
    if (screened.rows[r] == whole.rows[r] && hs == hw) continue;
    // a left-out row: entries zeroed, h kept (raised to 0 when it was below)
    if (!all_zero(screened.rows[r]) || all_zero(whole.rows[r]) || hs != std::max(hw, 0.0)) return out;
    out.push_back(r);
  }
  *pair = !out.empty();
  return out;
}

}  // namespace

TEST_CASE("the forced re-solve rebuilds the step's whole QP and the left-out rows hold at the screened answer") {
  const fs::path dir = cli_test::scratch_dir("cli_screen", "resolve");
  const fs::path dumps = dir / "qp", traj = dir / "t.json";
  const std::string env = "env TRAJGEN_CACHE_DIR=" + (dir / "cache").string() +
                          " TRAJGEN_CFLAGS='-O2 -DTG_SCREEN_FORCE_RESOLVE=1' ";
  const Run r = cli_test::sh(env + TRAJGEN_BINARY + " solve " + kSpec + " " + kScenario + " -o " + traj.string() +
                             " --dump-qp " + dumps.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);  // feasible

  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dumps)) files.push_back(e.path());
  std::sort(files.begin(), files.end());  // qp_NNN.json: solve order
  REQUIRE(files.size() >= 2);
  int pairs = 0, rows_checked = 0;
  double worst = -HUGE_VAL;  // largest g.x - h of a left-out row at the screened answer
  Qp prev = load(files[0]);
  for (size_t i = 1; i < files.size(); ++i) {
    Qp cur = load(files[i]);
    bool pair = false;
    const std::vector<size_t> left_out = left_out_rows(prev, cur, &pair);
    if (pair) {
      ++pairs;
      const json& x = prev.raw["x"];
      for (size_t row : left_out) {
        double gx = 0.0;
        for (const auto& [col, g] : cur.rows[row]) gx += g * x[col].get<double>();
        worst = std::max(worst, gx - cur.raw["h"][row].get<double>());
        ++rows_checked;
      }
    }
    prev = std::move(cur);
  }
  INFO("pairs " << pairs << ", left-out rows checked " << rows_checked << ", worst g.x - h " << worst);
  // The example's steps leave 24-52 clearance rows out (docs/scp_subproblem.md):
  // most solves are such pairs.
  CHECK(pairs >= 10);
  CHECK(rows_checked >= 10 * pairs);
  CHECK(worst <= 1e-9);

  const Run c = cli_test::trajgen("check " + kSpec + " " + kScenario + " " + traj.string());
  INFO(c.output);
  CHECK(c.exit_code == 0);
}
