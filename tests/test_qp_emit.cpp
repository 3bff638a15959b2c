// The emitted C: strict C99 with gcc and clang, no library calls but
// memcpy/memset, deterministic emission and bit-identical results; plus the
// readers and the `qp` command.
#include <catch2/catch.hpp>
#include "test_qp_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include "qp/kkt_structure.hpp"
#include "qp/qp_harness.hpp"
#include "qp/qp_json.hpp"
#include "qp/qps_reader.hpp"
#include "qp/scp_like_qp.hpp"
#include "test_qp_forms.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;
using namespace trajgen;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool have(const std::string& tool) {
  return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0;
}

const char* kRangedQps =
    "NAME          SMALL\n"
    "* a comment\n"
    "ROWS\n"
    " N  COST\n"
    " L  LIM1\n"
    " G  LIM2\n"
    " E  MYEQN\n"
    " E  RNGEQ\n"
    "COLUMNS\n"
    "    X1        COST         1.0   LIM1         1.0\n"
    "    X1        LIM2         1.0\n"
    "    X2        COST         2.0   LIM1         1.0\n"
    "    X2        MYEQN       -1.0   RNGEQ        1.0\n"
    "    X3        COST        -1.0   MYEQN        1.0\n"
    "RHS\n"
    "    RHS       COST        -2.5   LIM1         4.0\n"
    "    RHS       LIM2         1.0   MYEQN        7.0\n"
    "    RHS       RNGEQ        3.0\n"
    "RANGES\n"
    "    RNG       LIM1         2.5   RNGEQ       -1.0\n"
    "BOUNDS\n"
    " UP BND       X1           4.0\n"
    " MI BND       X2\n"
    " UP BND       X2           1.0\n"
    " FX BND       X3           2.0\n"
    "QUADOBJ\n"
    "    X1        X1           2.0\n"
    "    X2        X1           0.5\n"
    "ENDATA\n";

}  // namespace

TEST_CASE("emitted solver is strict C99 and calls only memcpy/memset", "[qp][emit]") {
  ScpLikeSize size;
  size.points = 6;
  size.obstacles = 3;
  size.coupling_rows = 10;
  size.slacks = 12;
  size.bound_rows = 10;
  size.equalities = 2;
  QpPattern pattern = scp_like_pattern(size);
  for (const NamedKktForm& form : kkt_forms()) {
    INFO(form.name << " form");
    fs::path dir = make_temp_dir("trajgen-test-emit");
    emit_qp_solver(pattern, form.options, dir);
    for (const std::string cc : {"gcc", "clang"}) {
      if (!have(cc)) {
        WARN(cc << " not found; skipped");
        continue;
      }
      for (const std::string opt : {"-O0", "-O2"}) {
        fs::path obj = dir / (cc + opt + ".o");
        std::string err;
        int rc = run_logged(cc + " -std=c99 -Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion -Wno-sign-conversion " +
                                opt + " -c '" + (dir / "tg_qp.c").string() + "' -o '" + obj.string() + "'",
                            dir / "cc.log", &err);
        INFO(cc << " " << opt << ": " << err << "\n" << slurp(dir / "cc.log"));
        REQUIRE(rc == 0);
        rc = run_logged("nm -u '" + obj.string() + "'", dir / "nm.txt", &err);
        REQUIRE(rc == 0);
        std::istringstream nm(slurp(dir / "nm.txt"));
        std::string kind, symbol;
        while (nm >> kind >> symbol) {
          INFO(cc << " " << opt << " needs " << symbol);
          CHECK((symbol == "memcpy" || symbol == "memset"));
        }
      }
    }
    // The header alone compiles as C99 too (a user includes it first).
    std::ofstream(dir / "only_header.c") << "#include \"tg_qp.h\"\nint main(void) { tg_qp_workspace w; (void)w; return 0; }\n";
    std::string err;
    CHECK(run_logged("cc -std=c99 -Wall -Wextra -Wpedantic -Werror -I'" + dir.string() + "' -c '" +
                         (dir / "only_header.c").string() + "' -o '" + (dir / "h.o").string() + "'",
                     dir / "h.log", &err) == 0);
    fs::remove_all(dir);
  }
}

TEST_CASE("emission is deterministic and results are bit-identical", "[qp][emit]") {
  ScpLikeSize size;
  size.points = 10;
  size.obstacles = 5;
  size.coupling_rows = 20;
  size.slacks = 30;
  size.bound_rows = 30;
  QpPattern pattern = scp_like_pattern(size);
  for (const NamedKktForm& form : kkt_forms()) {
    INFO(form.name << " form");
    fs::path a = make_temp_dir("trajgen-test-det"), b = make_temp_dir("trajgen-test-det");
    FactorReport ra = emit_qp_solver(pattern, form.options, a);
    FactorReport rb = emit_qp_solver(pattern, form.options, b);
    CHECK(slurp(a / "tg_qp.c") == slurp(b / "tg_qp.c"));
    CHECK(slurp(a / "tg_qp.h") == slurp(b / "tg_qp.h"));
    CHECK(ra.l_nnz == rb.l_nnz);
    CompiledQpSolver solver(pattern, a, form.options);
    KnownOptimumQp k = make_known_optimum_qp(pattern, 99, true);
    std::vector<QpRunResult> r = solver.run({k.qp, k.qp});
    REQUIRE(r.size() == 2);
    CHECK(r[0].status == 0);
    CHECK(r[0].x_text == r[1].x_text);
    CHECK(solver.workspace_bytes() == solver.report().workspace_bytes);
    fs::remove_all(a);
    fs::remove_all(b);
  }
}

TEST_CASE("the KKT form is chosen by modelled instructions and reported", "[qp][emit]") {
  // The SCP-sized pattern (n 211, m 1241) and one whose G rows are all short
  // (bounds only).
  QpPattern scp = scp_like_pattern(ScpLikeSize{});
  ScpLikeSize short_rows;
  short_rows.obstacles = 0;
  short_rows.coupling_rows = 0;
  QpPattern bounds = scp_like_pattern(short_rows);
  for (const QpPattern* pattern : {&scp, &bounds}) {
    fs::path dir = make_temp_dir("trajgen-test-form");
    FactorReport r = emit_qp_solver(*pattern, EmitOptions{}, dir);
    INFO("form " << r.kkt_form << ": modelled instructions full " << r.full_iteration_instructions
                 << ", condensed " << r.condensed_iteration_instructions);
    REQUIRE(r.condensed_iteration_instructions > 0);
    REQUIRE(r.full_iteration_instructions > 0);
    // The form emitted is within the 5 % tie of the fewest modelled instructions.
    const long long chosen =
        r.kkt_form == "full" ? r.full_iteration_instructions : r.condensed_iteration_instructions;
    CHECK(chosen <= 1.05 * std::min(r.full_iteration_instructions, r.condensed_iteration_instructions));
    CHECK(r.kkt_dim == pattern->n + pattern->p + pattern->m);
    if (r.kkt_form == "condensed") {
      CHECK(r.factor_dim == r.kkt_dim - r.eliminated_rows);
    } else {
      CHECK(r.factor_dim == r.kkt_dim);
    }
    const std::string header = slurp(dir / "tg_qp.h");
    CHECK(header.find("#define TG_QP_KKT_FORM \"" + r.kkt_form + "\"") != std::string::npos);
    fs::remove_all(dir);
  }
  // Forcing a form is obeyed.
  fs::path dir = make_temp_dir("trajgen-test-form");
  for (const NamedKktForm& form : kkt_forms()) {
    FactorReport r = emit_qp_solver(scp, form.options, dir);
    CHECK(r.kkt_form == (form.options.kkt_form == KktForm::full ? "full" : "condensed"));
  }
  fs::remove_all(dir);
}

TEST_CASE("the workspace of the SCP-sized solver fits in 256 KiB", "[qp][emit]") {
  QpPattern pattern = scp_like_pattern(ScpLikeSize{});  // n 211, m 1241 like ascent_n30
  std::vector<NamedKktForm> forms = kkt_forms();
  forms[2] = NamedKktForm{"automatic", EmitOptions{}};  // partly condensed forms store L and H: not held to it
  for (const NamedKktForm& form : forms) {
    fs::path dir = make_temp_dir("trajgen-test-ws");
    FactorReport r = emit_qp_solver(pattern, form.options, dir);
    INFO(form.name << " form: " << r.workspace_bytes << " bytes");
    CHECK(r.workspace_bytes <= 256 * 1024);
    fs::remove_all(dir);
  }
}

TEST_CASE("index tables have the narrowest type; identity and empty tables are not emitted", "[qp][emit]") {
  // Issue 12, item 2 (docs/qp_solver.md, "Memory"): every index of the
  // SCP-sized pattern fits in 16 bits.
  QpPattern pattern = scp_like_pattern(ScpLikeSize{});
  for (const NamedKktForm& form : kkt_forms()) {
    INFO(form.name << " form");
    fs::path dir = make_temp_dir("trajgen-test-tables");
    emit_qp_solver(pattern, form.options, dir);
    const std::string c = slurp(dir / "tg_qp.c"), h = slurp(dir / "tg_qp.h");
    CHECK(c.find("static const int ") == std::string::npos);
    CHECK(c.find("static const int32_t ") == std::string::npos);
    CHECK(c.find("\nconst int ") == std::string::npos);
    CHECK(h.find("extern const int") == std::string::npos);
    CHECK(h.find("extern const uint16_t tg_qp_G_rowind[") != std::string::npos);  // m = 1241
    CHECK(h.find("extern const uint8_t tg_qp_P_rowind[") != std::string::npos);   // n = 211
    if (form.options.kkt_form == KktForm::condensed) {
      const bool all_rows = form.options.condense_max_row_nnz > 1000;
      // All rows eliminated: elim_row would be the identity, no row kept.
      CHECK((c.find("static const uint16_t elim_row[") == std::string::npos) == all_rows);
      CHECK((c.find("#define ELIM_ROW(e) (e)") != std::string::npos) == all_rows);
      CHECK((c.find("kept_val[") == std::string::npos) == all_rows);
    }
    fs::remove_all(dir);
  }
}

TEST_CASE("the condensed workspace of the SCP-sized solver fits in 128 KiB", "[qp][emit]") {
  // No scaled copy of the data, scales as exponents, H in the solves' vectors
  // (docs/qp_solver.md, "Memory"); was 225 760 bytes.
  QpPattern pattern = scp_like_pattern(ScpLikeSize{});
  EmitOptions options;
  options.kkt_form = KktForm::condensed;
  fs::path dir = make_temp_dir("trajgen-test-ws128");
  CompiledQpSolver solver(pattern, dir, options);
  KnownOptimumQp k = make_known_optimum_qp(pattern, 7, true);
  std::vector<QpRunResult> r = solver.run({k.qp});
  REQUIRE(r.size() == 1);
  CHECK(r[0].status == 0);
  INFO(solver.workspace_bytes() << " bytes");
  CHECK(solver.workspace_bytes() == solver.report().workspace_bytes);
  CHECK(solver.workspace_bytes() <= 128 * 1024);
  fs::remove_all(dir);
}

TEST_CASE("a custom prefix names every exported symbol", "[qp][emit]") {
  QpPattern pattern = scp_like_pattern(ScpLikeSize{3, 1, 2, 3, 3, 1});
  fs::path dir = make_temp_dir("trajgen-test-prefix");
  EmitOptions options;
  options.prefix = "uav_qp";
  emit_qp_solver(pattern, options, dir);
  std::string err;
  REQUIRE(run_logged("cc -std=c99 -Wall -Wextra -Wpedantic -Werror -c '" + (dir / "uav_qp.c").string() + "' -o '" +
                         (dir / "u.o").string() + "'",
                     dir / "cc.log", &err) == 0);
  REQUIRE(run_logged("nm -g --defined-only '" + (dir / "u.o").string() + "'", dir / "nm.txt", &err) == 0);
  std::istringstream nm(slurp(dir / "nm.txt"));
  std::string addr, kind, symbol;
  int count = 0;
  while (nm >> addr >> kind >> symbol) {
    CHECK(symbol.rfind("uav_qp_", 0) == 0);
    ++count;
  }
  CHECK(count == 8);  // solve, default_settings, 6 pattern arrays
  CHECK_THROWS_AS(emit_qp_solver(pattern, EmitOptions{"9bad"}, dir), InputError);
  fs::remove_all(dir);
}

// The NaN/Inf tests are v - v == 0, which -ffast-math and -ffinite-math-only
// may fold away without a warning: the emitted solver refuses those flags.
TEST_CASE("the emitted solver does not compile under -ffast-math or -ffinite-math-only", "[qp][emit]") {
  QpPattern pattern = scp_like_pattern(ScpLikeSize{3, 1, 2, 3, 3, 1});
  fs::path dir = make_temp_dir("trajgen-test-fastmath");
  emit_qp_solver(pattern, EmitOptions{}, dir);
  std::vector<std::string> compilers{"cc"};
  if (have("clang")) compilers.push_back("clang");
  for (const std::string& cc : compilers) {
    auto compile = [&](const std::string& flags) {
      std::string err;
      int rc = run_logged(cc + " -std=c99 -O2 " + flags + " -c '" + (dir / "tg_qp.c").string() + "' -o '" +
                              (dir / "t.o").string() + "'",
                          dir / "cc.log", &err);
      return std::make_pair(rc, slurp(dir / "cc.log"));
    };
    INFO(cc);
    CHECK(compile("").first == 0);
    for (const std::string flags : {"-ffast-math", "-ffinite-math-only", "-O3 -ffast-math"}) {
      INFO(flags);
      auto [rc, log] = compile(flags);
      CHECK(rc != 0);
      CHECK(log.find("-ffast-math or -ffinite-math-only") != std::string::npos);
    }
    CHECK(compile("-ffinite-math-only -fno-finite-math-only").first == 0);
  }
  fs::remove_all(dir);
}

TEST_CASE("AMD ordering keeps the SCP-like KKT fill small", "[qp][emit]") {
  QpPattern pattern = scp_like_pattern(ScpLikeSize{});
  SymbolicLdl amd = symbolic_ldl(build_kkt_structure(pattern, kkt_ordering(pattern, KktOrdering::amd)));
  SymbolicLdl nat = symbolic_ldl(build_kkt_structure(pattern, kkt_ordering(pattern, KktOrdering::natural)));
  std::printf("SCP-like KKT: nnz(L) amd %lld natural %lld; factor flops amd %lld natural %lld\n", amd.l_nnz(),
              nat.l_nnz(), amd.factor_flops, nat.factor_flops);
  CHECK(amd.l_nnz() * 10 < nat.l_nnz());
}

TEST_CASE("QPS reader: ranges, bound types, objective constant", "[qp][reader]") {
  std::istringstream in(kRangedQps);
  QpInstance qp = read_qps(in, "small.qps");
  const QpPattern& p = qp.pattern;
  REQUIRE(p.n == 3);
  CHECK(qp.objective_constant == 2.5);
  CHECK(qp.q == std::vector<double>{1.0, 2.0, -1.0});
  // Equalities: MYEQN (-x2 + x3 = 7) and the fixed x3 = 2; RNGEQ with R < 0 is [2, 3].
  REQUIRE(p.p == 2);
  CHECK(qp.b == std::vector<double>{7.0, 2.0});
  // G rows: LIM1 <= 4, LIM1 >= 1.5, LIM2 >= 1, RNGEQ <= 3, RNGEQ >= 2, x1 <= 4, x1 >= 0, x2 <= 1.
  REQUIRE(p.m == 8);
  CHECK(qp.h == std::vector<double>{4.0, -1.5, -1.0, 3.0, -2.0, 4.0, -0.0, 1.0});
  // P upper triangle: (0,0) = 2, (0,1) = 0.5.
  CHECK(p.P.colptr == std::vector<int>{0, 1, 2, 2});
  CHECK(qp.P == std::vector<double>{2.0, 0.5});
  std::istringstream bad("NAME X\nROWS\n N OBJ\nCOLUMNS\n    X1 NOPE 1.0\nENDATA\n");
  try {
    read_qps(bad, "bad.qps");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "bad.qps:5: unknown row NOPE");
  }
}

TEST_CASE("QP JSON round trip and field errors", "[qp][reader]") {
  std::istringstream in(kRangedQps);
  QpInstance qp = read_qps(in, "small.qps");
  std::vector<double> x{1, 2, 3};
  nlohmann::json j = qp_to_json(qp, &x, 4.5);
  QpInstance back = qp_from_json(nlohmann::json::parse(j.dump()));
  CHECK(back.P == qp.P);
  CHECK(back.G == qp.G);
  CHECK(back.h == qp.h);
  CHECK(back.pattern.G.rowind == qp.pattern.G.rowind);
  CHECK(back.objective_constant == qp.objective_constant);
  j["G"]["rowind"][0] = 99;
  CHECK_THROWS_WITH(qp_from_json(j), Catch::Contains("G: row index 99 out of range"));
  j.erase("h");
  CHECK_THROWS_WITH(qp_from_json(j), "h: missing");
}

