#include "qp/qp_json.hpp"

#include <cmath>
#include <fstream>
#include <fmt/format.h>
#include "qp/kkt_structure.hpp"
#include "common/input_error.hpp"

namespace trajgen {
namespace {

using nlohmann::json;

const json& field(const json& j, const std::string& key, const std::string& path) {
  if (!j.is_object()) throw InputError(fmt::format("{}: must be an object", path.empty() ? "QP" : path));
  auto it = j.find(key);
  if (it == j.end()) throw InputError(fmt::format("{}: missing", path.empty() ? key : path + "." + key));
  return *it;
}

int read_int(const json& v, const std::string& name) {
  if (!v.is_number_integer()) throw InputError(fmt::format("{}: must be an integer", name));
  long long k = v.get<long long>();
  if (k < 0 || k > 100000000) throw InputError(fmt::format("{}: out of range ({})", name, k));
  return static_cast<int>(k);
}

std::vector<int> read_ints(const json& v, const std::string& name) {
  if (!v.is_array()) throw InputError(fmt::format("{}: must be an array of integers", name));
  std::vector<int> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(read_int(v[i], fmt::format("{}[{}]", name, i)));
  return out;
}

std::vector<double> read_doubles(const json& v, const std::string& name, size_t size) {
  if (!v.is_array()) throw InputError(fmt::format("{}: must be an array of numbers", name));
  if (v.size() != size) throw InputError(fmt::format("{}: has {} entries, expected {}", name, v.size(), size));
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) throw InputError(fmt::format("{}[{}]: must be a number", name, i));
    double d = v[i].get<double>();
    if (!std::isfinite(d)) throw InputError(fmt::format("{}[{}]: must be finite", name, i));
    out.push_back(d);
  }
  return out;
}

void read_csc(const json& j, const std::string& name, int rows, int cols, CscPattern& pattern,
              std::vector<double>& values) {
  pattern.rows = rows;
  pattern.cols = cols;
  pattern.colptr = read_ints(field(j, "colptr", name), name + ".colptr");
  pattern.rowind = read_ints(field(j, "rowind", name), name + ".rowind");
  values = read_doubles(field(j, "values", name), name + ".values", pattern.rowind.size());
}

json csc_json(const CscPattern& c, const std::vector<double>& values) {
  return json{{"colptr", c.colptr}, {"rowind", c.rowind}, {"values", values}};
}

}  // namespace

QpInstance qp_from_json(const json& j) {
  QpInstance qp;
  QpPattern& pat = qp.pattern;
  pat.n = read_int(field(j, "n", ""), "n");
  pat.p = read_int(field(j, "p", ""), "p");
  pat.m = read_int(field(j, "m", ""), "m");
  if (pat.n < 1) throw InputError("n: must be at least 1");
  read_csc(field(j, "P", ""), "P", pat.n, pat.n, pat.P, qp.P);
  read_csc(field(j, "A", ""), "A", pat.p, pat.n, pat.A, qp.A);
  read_csc(field(j, "G", ""), "G", pat.m, pat.n, pat.G, qp.G);
  qp.q = read_doubles(field(j, "q", ""), "q", pat.n);
  qp.b = read_doubles(field(j, "b", ""), "b", pat.p);
  qp.h = read_doubles(field(j, "h", ""), "h", pat.m);
  if (j.contains("objective_constant")) {
    const json& c = j["objective_constant"];
    if (!c.is_number() || !std::isfinite(c.get<double>()))
      throw InputError("objective_constant: must be a finite number");
    qp.objective_constant = c.get<double>();
  }
  validate_pattern(pat);
  return qp;
}

QpInstance read_qp_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON ({})", path, e.what()));
  }
  try {
    return qp_from_json(j);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
}

json qp_to_json(const QpInstance& qp, const std::vector<double>* x, std::optional<double> objective) {
  const QpPattern& pat = qp.pattern;
  json j{{"n", pat.n}, {"p", pat.p}, {"m", pat.m},
         {"P", csc_json(pat.P, qp.P)}, {"q", qp.q},
         {"A", csc_json(pat.A, qp.A)}, {"b", qp.b},
         {"G", csc_json(pat.G, qp.G)}, {"h", qp.h}};
  if (qp.objective_constant != 0.0) j["objective_constant"] = qp.objective_constant;
  if (x) j["x"] = *x;
  if (objective) j["objective"] = *objective;
  return j;
}

}  // namespace trajgen
