#include "qp/qp_emitter.hpp"

#include "qp/emitted_file.hpp"
#include <algorithm>
#include <map>
#include <cctype>
#include <cmath>
#include <fstream>
#include <fmt/format.h>
#include "qp/condensed_structure.hpp"
#include "qp/kkt_structure.hpp"
#include "qp/c_literals.hpp"
#include "qp/template_fill.hpp"
#include "qp/wcet_model.hpp"
#include "common/input_error.hpp"

namespace trajgen {
namespace {

constexpr int kMaxIterationsBound = 100;

bool is_c_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string alloc(long long count) { return std::to_string(std::max(count, 1LL)); }

// The solves' sol, res and permuted (3 dim); the condensed factorisation's
// H, scatter vector and scales of the factored unknowns live there too
// (never at the same time).
long long scratch_doubles(int dim, bool condensed, int factor_dim, long long factor_nnz) {
  return std::max(3LL * dim, condensed ? factor_nnz + 2LL * factor_dim : 0LL);
}

// The condensed form's assembled matrix H can be stored in the pattern of L
// (row k of L holds the entries above the diagonal of H's column k, zero
// where L fills in) followed by the diagonal: the factorisation then reads
// it through L's row tables and H's own pattern tables (kkt_colptr,
// kkt_rowind: flash) are not emitted. That costs no RAM when H, its scatter
// vector and the scales still fit in the solves' 3 dim doubles that they
// share (scratch_doubles), which is the usual case; otherwise H keeps its
// own pattern (fill-in would cost 8 bytes of RAM to save 2 of flash).
bool h_in_l_pattern(int dim, int factor_dim, long long l_nnz) {
  return l_nnz + 3LL * factor_dim <= 3LL * dim;
}
long long condensed_h_size(int dim, int factor_dim, long long factor_nnz, long long l_nnz) {
  return h_in_l_pattern(dim, factor_dim, l_nnz) ? l_nnz + factor_dim : factor_nnz;
}

// Every position in H (P_to_kkt, A_to_kkt, G_to_kkt, pair_pos) moves from
// H's own pattern to L's (h_in_l_pattern).
void move_h_to_l_pattern(CondensedStructure& cond, const SymbolicLdl& sym) {
  const KktStructure& kkt = cond.kkt;
  std::vector<int> h_pos(kkt.nnz(), -1);
  for (int k = 0; k < kkt.dim; ++k) {
    int t = sym.row_ptr[k];
    for (int q = kkt.colptr[k]; q < kkt.colptr[k + 1]; ++q) {
      const int r = kkt.rowind[q];
      if (r == k) {
        h_pos[q] = static_cast<int>(sym.l_nnz()) + k;
        continue;
      }
      while (t < sym.row_ptr[k + 1] && sym.row_col[t] < r) ++t;  // both ascending
      if (t == sym.row_ptr[k + 1] || sym.row_col[t] != r)
        throw std::logic_error("condensed KKT: an entry of H outside the pattern of L");
      h_pos[q] = t;
    }
  }
  auto move = [&h_pos](std::vector<int>& positions) {
    for (int& p : positions)
      if (p >= 0) p = h_pos[p];
  };
  move(cond.kkt.P_to_kkt);
  move(cond.kkt.A_to_kkt);
  move(cond.kkt.G_to_kkt);
  move(cond.pair_pos);
}

// The narrowest C integer type that holds every value (C99 <stdint.h>).
std::string index_type(const std::vector<int>& values) {
  int lo = 0, hi = 0;
  for (int v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo >= 0) return hi <= 0xFF ? "uint8_t" : hi <= 0xFFFF ? "uint16_t" : "int32_t";
  if (lo >= -128 && hi <= 127) return "int8_t";
  return lo >= -32768 && hi <= 32767 ? "int16_t" : "int32_t";
}

// sizeof(workspace) as the C compiler will lay it out: one pointer (8 bytes
// with its padding before the doubles, on 64- and 32-bit targets alike),
// doubles, four ints, the active-row list (one index per row of G), one
// signed char per KKT unknown (the scale exponents),
// padding to 8.
long long workspace_bytes(const QpPattern& qp, int dim, bool condensed, int factor_dim, long long factor_nnz,
                          long long l_nnz, long long eliminated) {
  auto a = [](long long c) { return std::max(c, 1LL); };
  long long n = a(qp.n), p = a(qp.p), m = a(qp.m);
  long long doubles = n + p + 2 * m                       // x y z s (the scaled iterates during a solve)
                      + 1                                 // cost scale
                      + m + 1                             // w = S/Z, reg_x
                      + a(l_nnz) + factor_dim             // Lx Dinv
                      + (condensed ? a(eliminated)        // W
                                   : a(static_cast<long long>(qp.P.nnz()) + qp.A.nnz() + qp.G.nnz()))  // vals
                      + dim                               // rhs
                      + scratch_doubles(dim, condensed, factor_dim, factor_nnz)  // sol res permuted | H scatter
                      + m;                                // r_g
  // the active-row list: one entry per row of G in the narrowest type (qp_emitter's index_type)
  const long long active_entry = qp.m <= 0x100 ? 1 : qp.m <= 0x10000 ? 2 : 4;
  long long bytes = 8 + doubles * 8 + 4 * 4 + active_entry * m + dim;  // data pointer, ..., four ints, active rows, scale exponents
  return (bytes + 7) / 8 * 8;
}

// The memory measure of the near-tie rule below: the workspace of the layout
// the rule was calibrated with (before the memory work of issue 12: scaled
// copy of P, A, G, four KKT vectors, separate scratch; docs/qp_solver.md,
// "Memory"). Kept so that the automatic choice, and so every result, stays
// as it was: with the new sizes 29 of 68 test patterns (random SCP-like,
// Maros-Meszaros) would move to a condensed form; that is a policy change to
// measure on its own, not part of a same-bits memory change.
long long tie_break_footprint(const QpPattern& qp, int dim, bool condensed, int factor_dim, long long factor_nnz,
                              long long l_nnz, long long eliminated) {
  auto a = [](long long c) { return std::max(c, 1LL); };
  long long n = a(qp.n), p = a(qp.p), m = a(qp.m);
  long long doubles = n + p + 2 * m + a(static_cast<long long>(qp.P.nnz()) + qp.A.nnz() + qp.G.nnz()) + n + p + 1 +
                      m + 1 + a(l_nnz) + factor_dim +
                      (condensed ? factor_dim + factor_nnz + 2 * a(eliminated) : 0) + 4 * dim + m + 3 * n;
  long long bytes = doubles * 8 + 2 * (n + p + m) * 4 + 3 * 4;
  return (bytes + 7) / 8 * 8;
}

// Work per IPM iteration: one factorisation and, measured, ~2.5 solves of
// the full system, each followed by a product with the full KKT matrix.
constexpr double kSolvesPerIteration = 2.5;

long long kkt_multiply_flops(const QpPattern& qp) {
  return 2LL * (2 * qp.P.nnz() + 2 * qp.A.nnz() + 2 * qp.G.nnz()) + 2LL * qp.m;
}

// Instructions per counted flop of the emitted loops (gcc 12 -O2, callgrind
// on the ascent_n30 subproblems, docs/qp_solver.md): up-looking LDL' 12,
// G'WG assembly 8, triangular solves 10, G products of a condensed solve 5.
// Two solves per iteration (the residual check is normally skipped).
long long modelled_instructions(long long ldl_flops, long long assembly_flops, long long lsolve_flops,
                                long long gprod_flops) {
  return 12 * ldl_flops + 8 * assembly_flops + 2 * (10 * lsolve_flops + 5 * gprod_flops);
}

// Forms whose modelled instructions are within this factor of the best count
// as equal; of those the smallest footprint wins (less memory traffic: the
// condensed form measured ~15 % faster at equal instruction counts;
// tie_break_footprint above).
constexpr double kInstructionTie = 1.05;

}  // namespace

FactorReport emit_qp_solver(const QpPattern& pattern, const EmitOptions& options,
                            const std::filesystem::path& dir) {
  validate_pattern(pattern);
  if (!is_c_identifier(options.prefix))
    throw InputError(fmt::format("prefix: \"{}\" is not a C identifier", options.prefix));
  if (options.max_iterations < 1 || options.max_iterations > kMaxIterationsBound)
    throw InputError(fmt::format("max_iterations: must be in [1, {}], got {}", kMaxIterationsBound,
                                 options.max_iterations));
  if (!(options.tolerance > 0 && options.tolerance < 1))
    throw InputError(fmt::format("tolerance: must be in (0, 1), got {}", options.tolerance));

  // Both forms are analysed; the emitted one is chosen by modelled instructions.
  const int dim = pattern.n + pattern.p + pattern.m;
  const std::vector<int> perm = kkt_ordering(pattern, KktOrdering::amd);
  const KktStructure full = build_kkt_structure(pattern, perm);
  const SymbolicLdl full_sym = symbolic_ldl(full);
  const long long mult = kkt_multiply_flops(pattern);
  auto condensed_gprod_flops = [](const CondensedStructure& c) {
    return 4 * c.elim_g_nnz() + 3 * static_cast<long long>(c.elim_rows.size());
  };
  struct Candidate {
    int limit = -1;  // -1: the full form
    long long flops = 0, instructions = 0, workspace = 0;
    long long footprint = 0;  // the near-tie rule's memory measure (tie_break_footprint)
  };
  Candidate full_candidate;
  full_candidate.flops =
      full_sym.factor_flops + static_cast<long long>(kSolvesPerIteration * (full_sym.solve_flops + mult));
  full_candidate.instructions = modelled_instructions(full_sym.factor_flops, 0, full_sym.solve_flops, 0);
  full_candidate.workspace = workspace_bytes(pattern, dim, false, full.dim, full.nnz(), full_sym.l_nnz(), 0);
  full_candidate.footprint = tie_break_footprint(pattern, dim, false, full.dim, full.nnz(), full_sym.l_nnz(), 0);
  // Candidate row limits: every distinct row length of G (automatic) or the one asked for.
  std::vector<int> limits;
  if (options.kkt_form == KktForm::condensed) {
    limits.push_back(options.condense_max_row_nnz);
  } else if (options.kkt_form == KktForm::automatic) {
    std::vector<int> row_nnz(pattern.m, 0);
    for (int r : pattern.G.rowind) row_nnz[r]++;
    std::sort(row_nnz.begin(), row_nnz.end());
    row_nnz.erase(std::unique(row_nnz.begin(), row_nnz.end()), row_nnz.end());
    for (int r : row_nnz)
      if (r > 0) limits.push_back(r);
  }
  std::vector<Candidate> condensed_candidates;
  for (int limit : limits) {
    const CondensedStructure c = build_condensed_structure(pattern, KktOrdering::amd, limit);
    const SymbolicLdl s = symbolic_ldl(c.kkt);
    Candidate k;
    k.limit = limit;
    k.flops = c.assembly_flops + s.factor_flops +
              static_cast<long long>(kSolvesPerIteration * (s.solve_flops + condensed_gprod_flops(c) + mult));
    k.instructions = modelled_instructions(s.factor_flops, c.assembly_flops, s.solve_flops, condensed_gprod_flops(c));
    k.workspace = workspace_bytes(pattern, dim, true, c.kkt.dim, condensed_h_size(dim, c.kkt.dim, c.kkt.nnz(), s.l_nnz()), s.l_nnz(),
                                  static_cast<long long>(c.elim_rows.size()));
    k.footprint = tie_break_footprint(pattern, dim, true, c.kkt.dim, c.kkt.nnz(), s.l_nnz(),
                                      static_cast<long long>(c.elim_rows.size()));
    condensed_candidates.push_back(k);
  }
  // Fewest modelled instructions; near-ties go to the smaller footprint.
  auto pick = [](const std::vector<Candidate>& all) {
    long long best = -1;
    for (const Candidate& k : all)
      if (best < 0 || k.instructions < best) best = k.instructions;
    const Candidate* chosen = nullptr;
    for (const Candidate& k : all)
      if (k.instructions <= kInstructionTie * static_cast<double>(best) &&
          (!chosen || k.footprint < chosen->footprint))
        chosen = &k;
    return chosen ? *chosen : Candidate{};
  };
  const Candidate best_condensed = pick(condensed_candidates);
  std::vector<Candidate> all = condensed_candidates;
  all.insert(all.begin(), full_candidate);
  const Candidate chosen = options.kkt_form == KktForm::full        ? full_candidate
                           : options.kkt_form == KktForm::condensed ? best_condensed
                                                                    : pick(all);
  const bool condensed = chosen.limit >= 0;
  const int best_limit = condensed ? chosen.limit : 0;
  CondensedStructure cond;
  SymbolicLdl cond_sym;
  if (condensed) {
    cond = build_condensed_structure(pattern, KktOrdering::amd, chosen.limit);
    cond_sym = symbolic_ldl(cond.kkt);
  }
  FactorReport report;
  report.full_iteration_flops = full_candidate.flops;
  report.full_iteration_instructions = full_candidate.instructions;
  if (!condensed_candidates.empty()) {
    report.condensed_iteration_flops = best_condensed.flops;
    report.condensed_iteration_instructions = best_condensed.instructions;
  }
  const KktStructure& kkt = condensed ? cond.kkt : full;
  const SymbolicLdl& sym = condensed ? cond_sym : full_sym;
  const long long eliminated = condensed ? static_cast<long long>(cond.elim_rows.size()) : 0;

  report.kkt_dim = dim;
  report.kkt_form = condensed ? "condensed" : "full";
  report.eliminated_rows = static_cast<int>(eliminated);
  report.eliminated_max_row_nnz = condensed ? best_limit : 0;
  report.factor_dim = kkt.dim;
  report.kkt_nnz = kkt.nnz();
  report.l_nnz = sym.l_nnz();
  report.assembly_flops = condensed ? cond.assembly_flops : 0;
  report.factor_flops = sym.factor_flops + report.assembly_flops;
  report.solve_flops = condensed ? cond_sym.solve_flops + condensed_gprod_flops(cond) : sym.solve_flops;
  const long long factor_storage = condensed ? condensed_h_size(dim, kkt.dim, kkt.nnz(), sym.l_nnz()) : kkt.nnz();
  report.workspace_bytes = workspace_bytes(pattern, dim, condensed, kkt.dim, factor_storage, sym.l_nnz(), eliminated);
  report.ordering = ordering_name(KktOrdering::amd);

  const std::string pl = options.prefix, pu = upper(options.prefix);
  TemplateValues v;
  v["ORIGIN"] = options.origin.empty() ? "QP solver" : options.origin;
  v["PL"] = pl;
  v["PU"] = pu;
  v["GUARD"] = pu + "_H";
  v["NAMES_INCLUDE"] = options.names_header.empty()
                           ? std::string()
                           : "#include \"" + options.names_header + "\" /* the spec's C names */\n\n";
  v["N"] = std::to_string(pattern.n);
  v["P"] = std::to_string(pattern.p);
  v["M"] = std::to_string(pattern.m);
  v["P_NNZ"] = std::to_string(pattern.P.nnz());
  v["A_NNZ"] = std::to_string(pattern.A.nnz());
  v["G_NNZ"] = std::to_string(pattern.G.nnz());
  v["N_ALLOC"] = alloc(pattern.n);
  v["P_ALLOC"] = alloc(pattern.p);
  v["M_ALLOC"] = alloc(pattern.m);
  v["P_NNZ_ALLOC"] = alloc(pattern.P.nnz());
  v["A_NNZ_ALLOC"] = alloc(pattern.A.nnz());
  v["G_NNZ_ALLOC"] = alloc(pattern.G.nnz());
  v["KKT_DIM"] = std::to_string(dim);
  v["FACTOR_DIM"] = std::to_string(kkt.dim);
  v["FACTOR_NNZ"] = std::to_string(kkt.nnz());
  v["KKT_FORM"] = report.kkt_form;
  v["KKT_FORM_WHY"] = fmt::format(
      "{}; modelled per IPM iteration: full {} flops / {} instructions, condensed {} / {}{}",
      options.kkt_form == KktForm::automatic ? "the cheaper one" : "chosen by the caller", report.full_iteration_flops,
      report.full_iteration_instructions, report.condensed_iteration_flops, report.condensed_iteration_instructions,
      condensed ? fmt::format("; {} rows of at most {} entries eliminated", eliminated, best_limit) : "");
  v["L_NNZ"] = std::to_string(sym.l_nnz());
  v["L_NNZ_ALLOC"] = alloc(sym.l_nnz());
  v["FACTOR_FLOPS"] = std::to_string(report.factor_flops);
  v["SOLVE_FLOPS"] = std::to_string(report.solve_flops);
  {
    const WcetSizes ws = wcet_sizes(pattern, report.factor_flops, report.solve_flops);
    const WcetBound m7 = wcet_bound_m7(ws), host = wcet_bound_host(ws);
    report.wcet_iteration_m7 = m7.iteration;
    report.wcet_overhead_m7 = m7.overhead;
    report.wcet_iteration_host = host.iteration;
    report.wcet_overhead_host = host.overhead;
    v["WCET_ITERATION_M7"] = std::to_string(m7.iteration);
    v["WCET_OVERHEAD_M7"] = std::to_string(m7.overhead);
    v["WCET_REFINE_STEP_M7"] = std::to_string(m7.refine_step);
    v["WCET_RUIZ_PASS_M7"] = std::to_string(m7.ruiz_pass);
    v["WCET_ITERATION_HOST"] = std::to_string(host.iteration);
    v["WCET_OVERHEAD_HOST"] = std::to_string(host.overhead);
    v["WCET_REFINE_STEP_HOST"] = std::to_string(host.refine_step);
    v["WCET_RUIZ_PASS_HOST"] = std::to_string(host.ruiz_pass);
    v["WCET_SCOPE"] =
        condensed ? "On another pattern they are the model's extrapolation, not a\n * measurement: the two scripts measure it (SPEC=..., GEN=...)."
                  : "This pattern is factored in the full form, on which the model\n * was not calibrated: an estimate only (the two scripts measure it).";
  }
  v["MAX_ITERATIONS_BOUND"] = std::to_string(kMaxIterationsBound);
  v["DEFAULT_MAX_ITERATIONS"] = std::to_string(options.max_iterations);
  v["DEFAULT_TOL_ABS"] = c_double(options.tolerance);
  v["DEFAULT_TOL_REL"] = c_double(options.tolerance);
  v["DEFAULT_TOL_INFEAS"] = c_double(1e-8);
  v["ORDERING"] = report.ordering;
  // Every index table: its initialiser NAME and its type NAME_T.
  auto table = [&v](const std::string& name, const std::vector<int>& values) {
    v[name] = c_int_array(values);
    v[name + "_T"] = index_type(values);
  };
  {
    std::vector<std::string> pow2;
    for (int e = -20; e <= 20; ++e) pow2.push_back(c_double(std::ldexp(1.0, e)));
    v["POW2_TABLE"] = c_initializer(pow2, 6);
  }
  table("P_COLPTR", pattern.P.colptr);
  table("P_ROWIND", pattern.P.rowind);
  table("A_COLPTR", pattern.A.colptr);
  table("A_ROWIND", pattern.A.rowind);
  table("G_COLPTR", pattern.G.colptr);
  table("G_ROWIND", pattern.G.rowind);
  {
    // G by rows (columns ascending within a row): the row-wise loops over the
    // active rows (residual products; the condensed form's assembly and
    // solves read the same tables when every row is eliminated).
    std::vector<std::vector<std::pair<int, int>>> rows(pattern.m);
    for (int j = 0; j < pattern.n; ++j)
      for (int k = pattern.G.colptr[j]; k < pattern.G.colptr[j + 1]; ++k) rows[pattern.G.rowind[k]].emplace_back(j, k);
    std::vector<int> rptr(1, 0), rval, rcol;
    for (const auto& row : rows) {
      for (const auto& [col, k] : row) {
        rval.push_back(k);
        rcol.push_back(col);
      }
      rptr.push_back(static_cast<int>(rval.size()));
    }
    table("G_RPTR", rptr);
    table("G_RVAL", rval);
    table("G_RCOL", rcol);
    std::vector<int> row_ids(std::max(pattern.m, 1));
    for (size_t r = 0; r < row_ids.size(); ++r) row_ids[r] = static_cast<int>(r);
    v["ACTIVE_T"] = index_type(row_ids);
  }
  table("KKT_PERM", kkt.perm);
  table("KKT_COLPTR", kkt.colptr);
  table("KKT_ROWIND", kkt.rowind);
  v["WORKSPACE_BYTES"] = std::to_string(report.workspace_bytes);
  v["SCRATCH"] = std::to_string(scratch_doubles(dim, condensed, kkt.dim, factor_storage));
  if (condensed) {
    if (h_in_l_pattern(dim, kkt.dim, sym.l_nnz())) {
      move_h_to_l_pattern(cond, sym);
      v["H_PATTERN"] = fmt::format(
          "/* H in the pattern of L: its column k above the diagonal is row k of L\n"
          " * (0 where L fills in), its diagonal follows L's entries (no table of its own) */\n"
          "#define HNNZ ({0}_L_NNZ + FDIM)\n#define H_COL_BEGIN(k) (row_ptr[k])\n"
          "#define H_COL_END(k) (row_ptr[(k) + 1])\n#define H_ROW(q) (row_col[q])\n"
          "#define H_DIAG(k) ({0}_L_NNZ + (k))",
          pu);
    } else {
      v["H_PATTERN"] = fmt::format(
          "/* H in its own pattern (permuted upper triangle, diagonal last in a column) */\n"
          "static const {} kkt_colptr[{} + 1] = {};\nstatic const {} kkt_rowind[{}] = {};\n"
          "#define HNNZ FNNZ\n#define H_COL_BEGIN(k) (kkt_colptr[k])\n#define H_COL_END(k) (kkt_colptr[(k) + 1] - 1)\n"
          "#define H_ROW(q) (kkt_rowind[q])\n#define H_DIAG(k) (kkt_colptr[(k) + 1] - 1)",
          index_type(kkt.colptr), kkt.dim, c_int_array(kkt.colptr), index_type(kkt.rowind), kkt.nnz(),
          c_int_array(kkt.rowind));
    }
  }
  if (condensed) {
    // Kept entries of G: value index and position in H.
    std::vector<int> kept_val, kept_pos;
    for (int k = 0; k < pattern.G.nnz(); ++k)
      if (kkt.G_to_kkt[k] >= 0) {
        kept_val.push_back(k);
        kept_pos.push_back(kkt.G_to_kkt[k]);
      }
    table("P_TO_H", kkt.P_to_kkt);
    table("A_TO_H", kkt.A_to_kkt);
    if (kept_val.empty()) {
      v["KEPT_TABLES"] = "/* (no row of G is kept) */";
      v["KEPT_ASSEMBLY"] = "";
    } else {
      v["KEPT_TABLES"] = fmt::format(
          "/* Kept rows of G: value index and its position in H. */\n"
          "static const {} kept_val[{}] = {};\n"
          "static const {} kept_pos[{}] = {};\n#define KEPT_NNZ {}",
          index_type(kept_val), kept_val.size(), c_int_array(kept_val), index_type(kept_pos), kept_pos.size(),
          c_int_array(kept_pos), kept_val.size());
      v["KEPT_ASSEMBLY"] = fmt::format(
          "  for (k = 0; k < KEPT_NNZ; ++k)\n"
          "    H[kept_pos[k]] = G[kept_val[k]];");
    }
    // Eliminated rows in order: when they are all rows of G, elim_row is the
    // identity and not emitted, and their tables are G by rows.
    bool identity = true;
    for (size_t e = 0; e < cond.elim_rows.size(); ++e) identity &= cond.elim_rows[e] == static_cast<int>(e);
    // Rows with the same columns have the same pair positions (the rows of
    // one segment, the obstacle slots of one point): their pairs are stored
    // once and pair_ptr[e] says where row e's begin in pair_pos. The
    // assembly adds exactly what it added with one copy per row.
    std::vector<int> pair_pos, pair_ptr;
    {
      std::map<std::vector<int>, int> first_of;  // a row's pair positions -> their offset
      int offset = 0;
      for (size_t e = 0; e + 1 < cond.g_ptr.size(); ++e) {
        const int r = cond.g_ptr[e + 1] - cond.g_ptr[e];
        const std::vector<int> pairs(cond.pair_pos.begin() + offset, cond.pair_pos.begin() + offset + r * (r + 1) / 2);
        offset += r * (r + 1) / 2;
        const auto [it, added] = first_of.emplace(pairs, static_cast<int>(pair_pos.size()));
        if (added) pair_pos.insert(pair_pos.end(), pairs.begin(), pairs.end());
        pair_ptr.push_back(it->second);
      }
      pair_ptr.push_back(static_cast<int>(pair_pos.size()));  // keeps the type wide enough for any start
    }
    table("PAIR_PTR", pair_ptr);
    {
      // Fixed-size kernels of the assembly's pair loop for the row lengths
      // that carry the most pairs (at most 4 lengths of 2..16 entries, each
      // >= 5 % of all pairs): unrolled, the row's values in registers, the
      // same operations in the same order as the loop (same bits).
      std::map<int, long long> pairs_of_len;
      long long all_pairs = 0;
      for (size_t e = 0; e + 1 < cond.g_ptr.size(); ++e) {
        const int r = cond.g_ptr[e + 1] - cond.g_ptr[e];
        pairs_of_len[r] += r * (r + 1) / 2;
        all_pairs += r * (r + 1) / 2;
      }
      std::vector<std::pair<long long, int>> ranked;
      for (const auto& [len, pairs] : pairs_of_len)
        if (len >= 2 && len <= 16 && 20 * pairs >= all_pairs) ranked.emplace_back(-pairs, len);
      std::sort(ranked.begin(), ranked.end());
      if (ranked.size() > 4) ranked.resize(4);
      std::vector<int> lens;
      for (const auto& r : ranked) lens.push_back(r.second);
      std::sort(lens.begin(), lens.end());
      const std::string pt = index_type(pair_pos);
      std::string kernels, cases;
      for (int len : lens) {
        kernels += fmt::format(
            "/* H[pp[.]] += (w g_a) g_b for the pairs a <= b (a-major) of a row of {} entries. */\n"
            "static void pairs_{}(double *restrict H, const {} *restrict pp, const double *restrict G,\n"
            "                     const {} *restrict val, double w) {{\n",
            len, len, pt, index_type(cond.g_val));
        for (int a = 0; a < len; ++a) kernels += fmt::format("  const double g{} = G[val[{}]];\n", a, a);
        kernels += "  double t;\n";
        int q = 0;
        for (int a = 0; a < len; ++a) {
          kernels += fmt::format("  t = w * g{};\n", a);
          for (int b = a; b < len; ++b) kernels += fmt::format("  H[pp[{}]] += t * g{};\n", q++, b);
        }
        kernels += "}\n";
        cases += fmt::format("      case {}: pairs_{}(H, pp, G, elim_val + start, Wr); break;\n", len, len);
      }
      // The condensed solve's two G products for the same lengths, unrolled
      // (same operations, same order).
      const std::string ct = index_type(cond.g_col), vt = index_type(cond.g_val);
      std::string gcases_s, gcases_g;
      for (int len : lens) {
        kernels += fmt::format(
            "/* x[col[a]] += G[val[a]] wb and the sum of G[val[a]] t[col[a]], a < {} (the solve's G products). */\n"
            "static void gscatter_{}(double *x, const {} *restrict col, const {} *restrict val, const double *restrict G, double wb) {{\n",
            len, len, ct, vt);
        for (int a = 0; a < len; ++a) kernels += fmt::format("  x[col[{}]] += G[val[{}]] * wb;\n", a, a);
        kernels += fmt::format(
            "}}\nstatic double ggather_{}(const double *restrict t, const {} *restrict col, const {} *restrict val, const double *restrict G) {{\n"
            "  double gx = 0.0;\n",
            len, ct, vt);
        for (int a = 0; a < len; ++a) kernels += fmt::format("  gx += G[val[{}]] * t[col[{}]];\n", a, a);
        kernels += "  return gx;\n}\n";
        gcases_s += fmt::format(
            "      case {}: gscatter_{}(x, elim_col + elim_ptr[e], elim_val + elim_ptr[e], G, wb); break;\n", len, len);
        gcases_g += fmt::format(
            "      case {}: gx = ggather_{}(t, elim_col + elim_ptr[e], elim_val + elim_ptr[e], G); break;\n", len, len);
      }
      const std::string sloop = "for (a = elim_ptr[e]; a < end; ++a) x[elim_col[a]] += G[elim_val[a]] * wb;";
      const std::string gloop = "for (a = elim_ptr[e]; a < end; ++a) gx += G[elim_val[a]] * t[elim_col[a]];";
      auto dispatch = [&](const std::string& cs, const std::string& loop) {
        return lens.empty() ? "      " + loop
                            : "      switch (end - elim_ptr[e]) {\n" + cs + "      default:\n        " + loop + "\n      }";
      };
      v["GSCATTER_DISPATCH"] = dispatch(gcases_s, sloop);
      v["GGATHER_DISPATCH"] = dispatch(gcases_g, gloop);
      // the loop reads the row's values once into g (then no index table but pair_pos)
      const std::string loop =
          "for (a = 0; a < len; ++a) g[a] = G[elim_val[start + a]];\n"
          "        for (a = 0; a < len; ++a) {\n"
          "          const double wga = Wr * g[a];\n"
          "          for (b = a; b < len; ++b) H[*pp++] += wga * g[b];\n"
          "        }";
      v["PAIR_KERNELS"] = kernels;
      v["PAIR_DISPATCH"] = lens.empty() ? "      " + loop
                                        : "      switch (len) { /* fixed-size kernels for the common lengths */\n" +
                                              cases + "      default:\n        " + loop + "\n      }";
    }
    if (identity && static_cast<int>(cond.elim_rows.size()) == pattern.m) {
      // The eliminated rows' tables are G by rows (G_rptr, ...): aliases, no copy.
      v["ELIM_ROW_TABLE"] =
          "#define ELIM_ROW(e) (e) /* every row of G, in order: no table */\n"
          "#define ELIM_OF_ROW(r) ((int)(r))\n"
          "#define elim_ptr G_rptr /* G by rows */\n"
          "#define elim_val G_rval\n"
          "#define elim_col G_rcol";
    } else {
      std::vector<int> of_row(std::max(pattern.m, 1), -1);
      for (size_t e = 0; e < cond.elim_rows.size(); ++e) of_row[cond.elim_rows[e]] = static_cast<int>(e);
      v["ELIM_ROW_TABLE"] = fmt::format(
          "static const {} elim_row[{}] = {};\n#define ELIM_ROW(e) (elim_row[e])\n"
          "/* elim_of_row[r]: the eliminated index e of row r, -1 for a kept row */\n"
          "static const {} elim_of_row[{}] = {};\n#define ELIM_OF_ROW(r) (elim_of_row[r])\n"
          "static const {} elim_ptr[{} + 1] = {};\n"
          "static const {} elim_val[{}] = {};\n"
          "static const {} elim_col[{}] = {};",
          index_type(cond.elim_rows), alloc(eliminated), c_int_array(cond.elim_rows), index_type(of_row),
          of_row.size(), c_int_array(of_row), index_type(cond.g_ptr), alloc(eliminated), c_int_array(cond.g_ptr),
          index_type(cond.g_val), alloc(cond.elim_g_nnz()), c_int_array(cond.g_val), index_type(cond.g_col),
          alloc(cond.elim_g_nnz()), c_int_array(cond.g_col));
    }
    v["ELIM_COUNT"] = std::to_string(eliminated);
    v["ELIM_MAX_NNZ"] = std::to_string(best_limit);
    {
      int longest = 0;  // the longest eliminated row (assembly's row buffer)
      for (size_t e = 0; e + 1 < cond.g_ptr.size(); ++e) longest = std::max(longest, cond.g_ptr[e + 1] - cond.g_ptr[e]);
      v["ELIM_MAX_NNZ_ALLOC"] = alloc(longest);
    }
    v["ELIM_ALLOC"] = alloc(eliminated);
    v["ELIM_NNZ_ALLOC"] = alloc(cond.elim_g_nnz());
    table("PAIR_POS", pair_pos);
    v["PAIRS_ALLOC"] = alloc(static_cast<long long>(pair_pos.size()));
    v["FACTOR_WORKSPACE"] = fmt::format("  double Lx[{}], Dinv[{}], W[{}]; /* the factor; W per eliminated row */",
                                        alloc(sym.l_nnz()), kkt.dim, alloc(eliminated));
    v["VALS_NOTE"] = "";
    v["SCRATCH_NOTE"] = "; while factoring: H, its scatter vector, the factored unknowns' scales";
  } else {
    // Where each KKT entry's value comes from in the concatenated scaled data.
    std::vector<int> value(kkt.nnz(), -1);
    const int pn = pattern.P.nnz(), an = pattern.A.nnz();
    for (int k = 0; k < pn; ++k) value[kkt.P_to_kkt[k]] = k;
    for (int k = 0; k < an; ++k) value[kkt.A_to_kkt[k]] = pn + k;
    for (int k = 0; k < pattern.G.nnz(); ++k) value[kkt.G_to_kkt[k]] = pn + an + k;
    table("KKT_VALUE", value);
    v["FACTOR_WORKSPACE"] = fmt::format(
        "  double vals[{}];  /* scaled P, A, G values (the factorisation reads them) */\n  double Lx[{}], Dinv[{}];",
        alloc(static_cast<long long>(pattern.P.nnz()) + pattern.A.nnz() + pattern.G.nnz()), alloc(sym.l_nnz()),
        kkt.dim);
    v["VALS_NOTE"] = " (but for the full form's copy, vals, that its factorisation reads)";
    v["SCRATCH_NOTE"] = "";
  }
  table("L_COLPTR", sym.L_colptr);
  table("L_ROWIND", sym.L_rowind);
  table("ROW_PTR", sym.row_ptr);
  table("ROW_COL", sym.row_col);
  table("ROW_POS", sym.row_pos);

  std::filesystem::create_directories(dir);
  write_emitted_file(dir / (pl + ".h"), fill_template(read_template("tg_qp.h.in"), v, "tg_qp.h.in"));
  // The form's tables and KKT functions (with the LDL' steps both forms
  // share) are filled first, then placed in the main template.
  v["LDL_FUNCTIONS"] = fill_template(read_template("tg_qp_ldl.c.in"), v, "tg_qp_ldl.c.in");
  const std::string form = condensed ? "condensed" : "full";
  for (const char* part : {"tables", "kkt"}) {
    const std::string name = fmt::format("tg_qp_{}_{}.c.in", form, part);
    v[std::string("FORM_") + (part == std::string("tables") ? "TABLES" : "FUNCTIONS")] =
        fill_template(read_template(name), v, name);
  }
  write_emitted_file(dir / (pl + ".c"), fill_template(read_template("tg_qp.c.in"), v, "tg_qp.c.in"));
  return report;
}

}  // namespace trajgen
