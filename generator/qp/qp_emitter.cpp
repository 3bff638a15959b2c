#include "qp/qp_emitter.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <fmt/format.h>
#include "qp/kkt_structure.hpp"
#include "qp/template_fill.hpp"
#include "spec/spec.hpp"

namespace trajgen {
namespace {

constexpr int kMaxIterationsBound = 100;

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", path.string()));
  out << text;
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
}

bool is_c_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string alloc(long long count) { return std::to_string(std::max(count, 1LL)); }

// sizeof(workspace) as the C compiler will lay it out (doubles and ints only).
long long workspace_bytes(const QpPattern& qp, const KktStructure& kkt, const SymbolicLdl& s) {
  auto a = [](long long c) { return std::max(c, 1LL); };
  long long n = a(qp.n), p = a(qp.p), m = a(qp.m), dim = kkt.dim;
  long long doubles = n + p + 2 * m                       // x y z s
                      + a(static_cast<long long>(qp.P.nnz()) + qp.A.nnz() + qp.G.nnz()) + n + p + m  // scaled data
                      + 2 * (n + p + m) + 1               // scales and inverses
                      + n + p + 2 * m + m                 // scaled iterate, w
                      + a(s.l_nnz()) + 2 * dim            // Lx Dinv scatter
                      + 5 * dim                           // rhs sol trial res permuted
                      + n + p + m + 3 * n + p + m         // residuals, products
                      + 3 * m;                            // ds_aff dz_aff ds
  long long bytes = doubles * 8 + 4;
  return (bytes + 7) / 8 * 8;
}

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

  const std::vector<int> perm = kkt_ordering(pattern, KktOrdering::amd);
  const KktStructure kkt = build_kkt_structure(pattern, perm);
  const SymbolicLdl sym = symbolic_ldl(kkt);

  FactorReport report;
  report.kkt_dim = kkt.dim;
  report.kkt_nnz = kkt.nnz();
  report.l_nnz = sym.l_nnz();
  report.factor_flops = sym.factor_flops;
  report.solve_flops = sym.solve_flops;
  report.workspace_bytes = workspace_bytes(pattern, kkt, sym);
  report.ordering = ordering_name(KktOrdering::amd);

  const std::string pl = options.prefix, pu = upper(options.prefix);
  TemplateValues v;
  v["ORIGIN"] = options.origin.empty() ? "QP solver" : options.origin;
  v["PL"] = pl;
  v["PU"] = pu;
  v["GUARD"] = pu + "_H";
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
  v["KKT_DIM"] = std::to_string(kkt.dim);
  v["KKT_NNZ"] = std::to_string(kkt.nnz());
  v["L_NNZ"] = std::to_string(sym.l_nnz());
  v["L_NNZ_ALLOC"] = alloc(sym.l_nnz());
  v["FACTOR_FLOPS"] = std::to_string(sym.factor_flops);
  v["SOLVE_FLOPS"] = std::to_string(sym.solve_flops);
  v["MAX_ITERATIONS_BOUND"] = std::to_string(kMaxIterationsBound);
  v["DEFAULT_MAX_ITERATIONS"] = std::to_string(options.max_iterations);
  v["DEFAULT_TOL_ABS"] = c_double(options.tolerance);
  v["DEFAULT_TOL_REL"] = c_double(options.tolerance);
  v["DEFAULT_TOL_INFEAS"] = c_double(1e-8);
  v["ORDERING"] = report.ordering;
  v["IDX_T"] = kkt.dim <= 65535 ? "unsigned short" : "int";
  v["P_COLPTR"] = c_int_array(pattern.P.colptr);
  v["P_ROWIND"] = c_int_array(pattern.P.rowind);
  v["A_COLPTR"] = c_int_array(pattern.A.colptr);
  v["A_ROWIND"] = c_int_array(pattern.A.rowind);
  v["G_COLPTR"] = c_int_array(pattern.G.colptr);
  v["G_ROWIND"] = c_int_array(pattern.G.rowind);
  v["KKT_PERM"] = c_int_array(kkt.perm);
  v["KKT_COLPTR"] = c_int_array(kkt.colptr);
  v["KKT_ROWIND"] = c_int_array(kkt.rowind);
  {
    // Where each KKT entry's value comes from in the concatenated scaled data.
    std::vector<int> value(kkt.nnz(), -1);
    const int pn = pattern.P.nnz(), an = pattern.A.nnz();
    for (int k = 0; k < pn; ++k) value[kkt.P_to_kkt[k]] = k;
    for (int k = 0; k < an; ++k) value[kkt.A_to_kkt[k]] = pn + k;
    for (int k = 0; k < pattern.G.nnz(); ++k) value[kkt.G_to_kkt[k]] = pn + an + k;
    v["KKT_VALUE"] = c_int_array(value);
  }
  v["VALS_ALLOC"] = alloc(static_cast<long long>(pattern.P.nnz()) + pattern.A.nnz() + pattern.G.nnz());
  v["L_COLPTR"] = c_int_array(sym.L_colptr);
  v["L_ROWIND"] = c_int_array(sym.L_rowind);
  v["ROW_PTR"] = c_int_array(sym.row_ptr);
  v["ROW_COL"] = c_int_array(sym.row_col);
  v["ROW_POS"] = c_int_array(sym.row_pos);

  std::filesystem::create_directories(dir);
  write_file(dir / (pl + ".h"), fill_template(read_template("tg_qp.h.in"), v, "tg_qp.h.in"));
  write_file(dir / (pl + ".c"), fill_template(read_template("tg_qp.c.in"), v, "tg_qp.c.in"));
  return report;
}

}  // namespace trajgen
