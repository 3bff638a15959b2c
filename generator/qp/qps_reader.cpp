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
#include "spec/spec.hpp"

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

class QpsParser {
 public:
  QpsParser(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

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
        if (section == "QSECTION" || section == "HESSIAN") section = "QUADOBJ";
        if (section == "NAME" || section == "ROWS" || section == "COLUMNS" || section == "RHS" ||
            section == "RANGES" || section == "BOUNDS" || section == "QUADOBJ")
          continue;
        if (section == "OBJSENSE") fail("OBJSENSE is not supported (only minimisation)");
        fail(fmt::format("unknown section {}", section));
      }
      if (section == "ROWS") rows_line(tok);
      else if (section == "COLUMNS") columns_line(tok);
      else if (section == "RHS") rhs_line(tok, false);
      else if (section == "RANGES") rhs_line(tok, true);
      else if (section == "BOUNDS") bounds_line(tok);
      else if (section == "QUADOBJ") quad_line(tok);
      else fail("data line outside a section");
    }
    if (!ended_) fail("missing ENDATA");
    if (objective_.empty()) fail("ROWS: no objective (N) row");
    return build();
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(fmt::format("{}:{}: {}", source_, line_no_, why));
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
        objective_constant_ = -v;
      } else if (r >= 0) {
        if (ranges) { rows_[r].range = v; rows_[r].has_range = true; }
        else rows_[r].rhs = v;
      }
    }
  }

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

  void quad_line(const std::vector<std::string>& tok) {
    if (tok.size() != 3) fail("QUADOBJ: expected \"<column> <column> <value>\"");
    int i = existing_column(tok[0]), j = existing_column(tok[1]);
    double v = number(tok[2]);
    if (!std::isfinite(v)) fail("QUADOBJ: infinite coefficient");
    quad_.emplace_back(std::min(i, j), std::max(i, j), v);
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
      if (lo > up) throw InputError(fmt::format("{}: BOUNDS: column {} has lower bound {} above upper bound {}",
                                                source_, col_names_[c], lo, up));
      std::vector<std::pair<int, double>> unit{{c, 1.0}};
      if (lo == up) add_row(A, b, unit, 1.0, lo);
      else {
        if (std::isfinite(up)) add_row(G, h, unit, 1.0, up);
        if (std::isfinite(lo)) add_row(G, h, unit, -1.0, lo);
      }
    }
    for (auto& [i, j, v] : quad_) P.add(i, j, v);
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

  std::istream& in_;
  std::string source_;
  int line_no_ = 0;
  bool ended_ = false;
  std::string objective_;
  std::unordered_map<std::string, int> row_index_, col_index_;
  std::vector<Row> rows_;
  std::vector<std::string> col_names_;
  std::vector<double> q_, lo_, up_;
  std::vector<std::tuple<int, int, double>> entries_, quad_;
  double objective_constant_ = 0.0;
};

}  // namespace

QpInstance read_qps(std::istream& in, const std::string& source_name) {
  return QpsParser(in, source_name).parse();
}

QpInstance read_qps_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  return read_qps(in, path);
}

}  // namespace trajgen
