#include "qp/qps_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <vector>
#include <fmt/format.h>
#include "qp/csc_builder.hpp"
#include "common/input_error.hpp"

namespace trajgen {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kInfThreshold = 1e20;  // the usual MPS convention for "no bound"

struct Row {
  char type;  // 'E', 'L', 'G'
  double rhs = 0.0;
  double range = 0.0;
  bool has_range = false;
};

// An error at a line; the reader turns the one it reports into InputError.
struct QpsError {
  int line;
  std::string message;
};

// Free MPS: fields separated by blanks, names without blanks. Fixed MPS:
// fields at columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61, names may hold
// blanks (QFORPLAN's rows are "DEDO3 1R").
enum class Layout { free, fixed };

class QpsParser {
 public:
  QpsParser(const std::string& text, std::string source, Layout layout)
      : in_(text), source_(std::move(source)), layout_(layout) {}

  QpInstance parse() {
    std::string line, section;
    while (std::getline(in_, line)) {
      ++line_no_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '*') continue;
      std::vector<std::string> tok = split(line);
      if (tok.empty()) continue;
      if (line[0] != ' ' && line[0] != '\t') {  // a section header
        section = tok[0];
        if (section == "ENDATA") { ended_ = true; break; }
        if (section == "HESSIAN") section = "QUADOBJ";
        if (section == "QSECTION") section = "QMATRIX";
        if (section == "NAME" || section == "ROWS" || section == "COLUMNS" || section == "RHS" ||
            section == "RANGES" || section == "BOUNDS" || section == "QUADOBJ" || section == "QMATRIX")
          continue;
        if (section == "OBJSENSE") fail("OBJSENSE is not supported (only minimisation)");
        fail(fmt::format("unknown section {}", section));
      }
      if (layout_ == Layout::fixed) tok = fixed_fields(line, section);
      if (section == "ROWS") rows_line(tok);
      else if (section == "COLUMNS") columns_line(tok);
      else if (section == "RHS") rhs_line(tok, false);
      else if (section == "RANGES") rhs_line(tok, true);
      else if (section == "BOUNDS") bounds_line(tok);
      else if (section == "QUADOBJ") quad_line(tok, false);
      else if (section == "QMATRIX") quad_line(tok, true);
      else fail("data line outside a section");
    }
    if (!ended_) fail("missing ENDATA");
    if (objective_.empty()) fail("ROWS: no objective (N) row");
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw QpsError{line_no_, fmt::format("{}:{}: {}", source_, line_no_, why)};
  }

  // The fixed-layout fields of a data line, in the order the free layout
  // gives them (the set name of RHS/RANGES/BOUNDS kept even when blank).
  static std::vector<std::string> fixed_fields(const std::string& line, const std::string& section) {
    auto field = [&](size_t first, size_t last) {  // 1-based, inclusive
      if (line.size() < first) return std::string();
      std::string f = line.substr(first - 1, last - first + 1);
      size_t a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
      return a == std::string::npos ? std::string() : f.substr(a, b - a + 1);
    };
    const std::string f1 = field(2, 3), f2 = field(5, 12), f3 = field(15, 22), f4 = field(25, 36),
                      f5 = field(40, 47), f6 = field(50, 61);
    std::vector<std::string> tok;
    if (section == "ROWS") tok = {f1, f2};
    else if (section == "BOUNDS") tok = f4.empty() ? std::vector<std::string>{f1, f2, f3}
                                                   : std::vector<std::string>{f1, f2, f3, f4};
    else if (section == "QUADOBJ" || section == "QMATRIX") tok = {f2, f3, f4};
    else  // COLUMNS, RHS, RANGES: one or two (row, value) pairs
      tok = f5.empty() ? std::vector<std::string>{f2, f3, f4} : std::vector<std::string>{f2, f3, f4, f5, f6};
    return tok;
  }

  static std::vector<std::string> split(const std::string& s) {
    std::istringstream ss(s);
    std::vector<std::string> out;
    std::string t;
    while (ss >> t) out.push_back(t);
    return out;
  }

  double number(const std::string& s) const {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') fail(fmt::format("\"{}\" is not a number", s));
    if (std::isnan(v)) fail(fmt::format("\"{}\" is NaN", s));
    return v;
  }

  int column(const std::string& name) {
    auto it = col_index_.find(name);
    if (it != col_index_.end()) return it->second;
    int k = static_cast<int>(col_names_.size());
    col_index_.emplace(name, k);
    col_names_.push_back(name);
    q_.push_back(0.0);
    lo_.push_back(0.0);
    up_.push_back(kInf);
    return k;
  }

  int existing_column(const std::string& name) const {
    auto it = col_index_.find(name);
    if (it == col_index_.end()) fail(fmt::format("unknown column {}", name));
    return it->second;
  }

  // -1: the objective; -2: a free (extra N) row, ignored; else the row index.
  int row(const std::string& name) const {
    if (name == objective_) return -1;
    auto it = row_index_.find(name);
    if (it == row_index_.end()) fail(fmt::format("unknown row {}", name));
    return it->second;
  }

  void rows_line(const std::vector<std::string>& tok) {
    if (tok.size() != 2) fail("ROWS: expected \"<type> <name>\"");
    const std::string& type = tok[0];
    if (type == "N") {
      if (objective_.empty()) objective_ = tok[1];
      else row_index_.emplace(tok[1], -2);
      return;
    }
    if (type != "E" && type != "L" && type != "G") fail(fmt::format("ROWS: unknown row type {}", type));
    if (row_index_.count(tok[1]) || tok[1] == objective_) fail(fmt::format("ROWS: duplicate row {}", tok[1]));
    row_index_.emplace(tok[1], static_cast<int>(rows_.size()));
    rows_.push_back(Row{type[0]});
  }

  void columns_line(const std::vector<std::string>& tok) {
    if (tok.size() >= 3 && (tok[1] == "'MARKER'" || tok[1] == "MARKER"))
      fail("COLUMNS: integer MARKER sections are not supported (continuous QP only)");
    if (tok.size() != 3 && tok.size() != 5) fail("COLUMNS: expected \"<column> <row> <value> [<row> <value>]\"");
    int c = column(tok[0]);
    for (size_t k = 1; k + 1 < tok.size(); k += 2) {
      int r = row(tok[k]);
      double v = number(tok[k + 1]);
      if (!std::isfinite(v)) fail("COLUMNS: infinite coefficient");
      if (r == -1) q_[c] += v;
      else if (r >= 0) entries_.emplace_back(r, c, v);
    }
  }

  static bool infinite(double v) { return std::abs(v) >= kInfThreshold; }

  // A right-hand side or range is refused when it leaves the row
  // meaningless: an infinite objective constant or equality value, an
  // L row <= -inf or a G row >= +inf (never true), a range on an infinite
  // right-hand side. L <= +inf and G >= -inf just drop that side.
  void rhs_line(const std::vector<std::string>& tok, bool ranges) {
    const char* what = ranges ? "RANGES" : "RHS";
    // The set name is optional: an odd count of fields has it.
    size_t first = tok.size() % 2 == 1 ? 1 : 0;
    if (tok.size() < 2 || tok.size() > 5) fail(fmt::format("{}: expected \"[<set>] <row> <value> [<row> <value>]\"", what));
    for (size_t k = first; k + 1 < tok.size(); k += 2) {
      int r = row(tok[k]);
      double v = number(tok[k + 1]);
      if (r == -1) {
        if (ranges) fail("RANGES: the objective row has no range");
        if (infinite(v)) fail(fmt::format("RHS: objective constant {} is infinite", tok[k + 1]));
        objective_constant_ = -v;
      } else if (r >= 0) {
        Row& target = rows_[r];
        if (ranges) {
          if (infinite(target.rhs))
            fail(fmt::format("RANGES: row {} has an infinite right-hand side; a range on it means nothing", tok[k]));
          target.range = v;
          target.has_range = true;
        } else {
          if (infinite(v) && (target.type == 'E' || (target.type == 'L') == (v < 0)))
            fail(fmt::format("RHS: row {} ({}) with right-hand side {} can never hold", tok[k],
                             target.type == 'E' ? "= " : target.type == 'L' ? "<=" : ">=", tok[k + 1]));
          target.rhs = v;
        }
      }
    }
  }

  // |value| >= 1e20 is infinite (the CPLEX/Gurobi convention; it includes the
  // 1e30 of many MPS writers). Infinity is accepted only on the side where it
  // means "no bound": UP +inf, LO -inf. UP -inf, LO +inf and FX +-inf are
  // refused: no point satisfies them.
  void bounds_line(const std::vector<std::string>& tok) {
    if (tok.empty()) return;
    const std::string& type = tok[0];
    bool valued = type == "UP" || type == "LO" || type == "FX";
    if (type == "BV" || type == "LI" || type == "UI" || type == "SC")
      fail(fmt::format("BOUNDS: {} (integer) bounds are not supported (continuous QP only)", type));
    if (!valued && type != "FR" && type != "MI" && type != "PL") fail(fmt::format("BOUNDS: unknown bound type {}", type));
    size_t need = valued ? 3 : 2;  // without the optional set name
    if (tok.size() != need && tok.size() != need + 1) fail(fmt::format("BOUNDS: wrong number of fields for {}", type));
    size_t at = tok.size() == need + 1 ? 2 : 1;
    int c = existing_column(tok[at]);
    double v = valued ? number(tok[at + 1]) : 0.0;
    if (valued && infinite(v) && (type == "FX" || (type == "UP") == (v < 0)))
      fail(fmt::format("BOUNDS: {} {} on column {} can never hold (|value| >= 1e20 is infinite)", type,
                       tok[at + 1], tok[at]));
    bound_line_[c] = line_no_;
    if (type == "UP") {
      // MPS convention: a negative upper bound on a default-bounded column frees its lower bound.
      if (v < 0 && lo_[c] == 0.0) lo_[c] = -kInf;
      up_[c] = v;
    } else if (type == "LO") lo_[c] = v;
    else if (type == "FX") lo_[c] = up_[c] = v;
    else if (type == "FR") { lo_[c] = -kInf; up_[c] = kInf; }
    else if (type == "MI") lo_[c] = -kInf;
    else if (type == "PL") up_[c] = kInf;
  }

  // QUADOBJ (and HESSIAN) lists one triangle: (i, j) stands for both P_ij
  // and P_ji. A QUADOBJ that lists (i, j) and (j, i), or an entry twice, is
  // ambiguous (a full matrix under the wrong header, or a typo) and refused
  // with both lines. QMATRIX (and QSECTION) lists the full matrix Q of
  // 1/2 x'Qx: P is its symmetric part, P_ij = (Q_ij + Q_ji) / 2, so a
  // symmetric listing counts each off-diagonal pair once.
  void quad_line(const std::vector<std::string>& tok, bool full) {
    const char* what = full ? "QMATRIX" : "QUADOBJ";
    if (tok.size() != 3) fail(fmt::format("{}: expected \"<column> <column> <value>\"", what));
    if (!quad_kind_.empty() && quad_kind_ != what)
      fail(fmt::format("{}: the file already has a {} section; give P once", what, quad_kind_));
    quad_kind_ = what;
    int i = existing_column(tok[0]), j = existing_column(tok[1]);
    double v = number(tok[2]);
    if (!std::isfinite(v)) fail(fmt::format("{}: infinite coefficient", what));
    if (auto it = quad_.find({i, j}); it != quad_.end())
      fail(fmt::format("{}: entry ({}, {}) given twice (also at line {})", what, tok[0], tok[1], it->second.line));
    if (auto it = quad_.find({j, i}); !full && it != quad_.end())
      fail(fmt::format("QUADOBJ: ({}, {}) mirrors ({}, {}) at line {}; QUADOBJ lists one triangle, "
                       "a full symmetric matrix belongs in QMATRIX",
                       tok[0], tok[1], tok[1], tok[0], it->second.line));
    quad_.emplace(std::make_pair(i, j), QuadEntry{full && i != j ? 0.5 * v : v, line_no_});
  }

  QpInstance build() {
    const int n = static_cast<int>(col_names_.size());
    if (n == 0) fail("no columns");
    // Constraint rows by index, for splitting into A and G rows.
    std::vector<std::vector<std::pair<int, double>>> by_row(rows_.size());
    for (auto& [r, c, v] : entries_) by_row[r].emplace_back(c, v);
    CscBuilder A(n), G(n), P(n);
    std::vector<double> b, h;
    auto clean = [](double v) { return std::abs(v) >= kInfThreshold ? std::copysign(kInf, v) : v; };
    auto add_row = [&](CscBuilder& M, std::vector<double>& rhs, const std::vector<std::pair<int, double>>& coef,
                       double sign, double value) {
      int r = static_cast<int>(rhs.size());
      for (auto& [c, v] : coef) M.add(r, c, sign * v);
      rhs.push_back(sign * value);
    };
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      double lo = -kInf, up = kInf, rhs = clean(row.rhs), R = row.has_range ? clean(row.range) : 0.0;
      if (row.type == 'E') {
        lo = up = rhs;
        if (row.has_range) { if (R > 0) up = rhs + std::abs(R); else lo = rhs - std::abs(R); }
      } else if (row.type == 'L') {
        up = rhs;
        if (row.has_range) lo = rhs - std::abs(R);
      } else {
        lo = rhs;
        if (row.has_range) up = rhs + std::abs(R);
      }
      if (std::isinf(lo) && std::isinf(up) && lo == up) fail(fmt::format("row {}: infinite right-hand side", r));
      if (lo == up) add_row(A, b, by_row[r], 1.0, lo);
      else {
        if (std::isfinite(up)) add_row(G, h, by_row[r], 1.0, up);
        if (std::isfinite(lo)) add_row(G, h, by_row[r], -1.0, lo);
      }
    }
    for (int c = 0; c < n; ++c) {
      double lo = clean(lo_[c]), up = clean(up_[c]);
      if (lo > up) {
        line_no_ = bound_line_[c];
        fail(fmt::format("BOUNDS: column {} has lower bound {} above upper bound {}", col_names_[c], lo, up));
      }
      std::vector<std::pair<int, double>> unit{{c, 1.0}};
      if (lo == up) add_row(A, b, unit, 1.0, lo);
      else {
        if (std::isfinite(up)) add_row(G, h, unit, 1.0, up);
        if (std::isfinite(lo)) add_row(G, h, unit, -1.0, lo);
      }
    }
    for (auto& [ij, e] : quad_) P.add(std::min(ij.first, ij.second), std::max(ij.first, ij.second), e.value);
    QpInstance qp;
    qp.pattern.n = n;
    qp.pattern.p = static_cast<int>(b.size());
    qp.pattern.m = static_cast<int>(h.size());
    P.finish(n, qp.pattern.P, qp.P);
    A.finish(qp.pattern.p, qp.pattern.A, qp.A);
    G.finish(qp.pattern.m, qp.pattern.G, qp.G);
    qp.q = q_;
    qp.b = b;
    qp.h = h;
    qp.objective_constant = objective_constant_;
    return qp;
  }

  struct QuadEntry {
    double value;
    int line;
  };

  std::istringstream in_;
  std::string source_;
  Layout layout_;
  int line_no_ = 0;
  bool ended_ = false;
  std::string objective_;
  std::unordered_map<std::string, int> row_index_, col_index_;
  std::vector<Row> rows_;
  std::vector<std::string> col_names_;
  std::vector<double> q_, lo_, up_;
  std::vector<std::tuple<int, int, double>> entries_;
  std::map<std::pair<int, int>, QuadEntry> quad_;  // as listed: (i, j) -> value (halved off-diagonal in QMATRIX)
  std::string quad_kind_;
  std::unordered_map<int, int> bound_line_;  // column -> line of its last BOUNDS entry
  double objective_constant_ = 0.0;
};

}  // namespace

// Free layout first (most files); a file it cannot read is tried in the
// fixed layout. When both fail, the error reported is the one that got
// further into the file (the free one on a tie): it is the likelier reason.
QpInstance read_qps(std::istream& in, const std::string& source_name) {
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  try {
    return QpsParser(text, source_name, Layout::free).parse();
  } catch (const QpsError& free_error) {
    try {
      return QpsParser(text, source_name, Layout::fixed).parse();
    } catch (const QpsError& fixed_error) {
      throw InputError(fixed_error.line > free_error.line ? fixed_error.message : free_error.message);
    }
  }
}

QpInstance read_qps_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  return read_qps(in, path);
}

}  // namespace trajgen
