// OCP trajectory <-> JSON (ocp_trajectory.hpp). Strict about the fields the
// format requires, silent about extra ones (formats.md: trajectories may
// carry extra fields).
#include "spec/ocp_trajectory.hpp"

#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "common/input_error.hpp"
#include "spec/json_file.hpp"
#include "spec/json_reader.hpp"

namespace trajgen {
namespace {

const nlohmann::json& required(const nlohmann::json& j, const char* key, const std::string& parent) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(field_path(parent, key) + ": missing (required field)");
  return *it;
}

std::string string_field(const nlohmann::json& j, const char* key) {
  const nlohmann::json& s = required(j, key, "");
  if (!s.is_string()) throw InputError(fmt::format("{}: must be a string, not {}", key, json_kind(s)));
  return s.get<std::string>();
}

int count_field(const nlohmann::json& j, const char* key) {
  const nlohmann::json& n = required(j, key, "");
  if (!n.is_number_integer() || n.get<long long>() < 0 || n.get<long long>() > std::numeric_limits<int>::max())
    throw InputError(fmt::format("{}: must be a non-negative integer, not {}", key, n.dump()));
  return n.get<int>();
}

// null is how a non-finite number is written; a claimed figure may be one.
double number_or_null(const nlohmann::json& j, const char* key) {
  const nlohmann::json& n = required(j, key, "");
  if (n.is_null()) return std::numeric_limits<double>::quiet_NaN();
  return read_finite_number(n, key);
}

double finite_number(const nlohmann::json& j, const std::string& path) {
  if (j.is_null()) throw InputError(path + ": must be a finite number, not null (a NaN or Inf was written)");
  return read_finite_number(j, path);
}

}  // namespace

const std::vector<std::string>& ocp_trajectory_approaches() {
  static const std::vector<std::string> names = {"ocp_cold", "ocp_warm", "ipopt_cold", "ipopt_warm"};
  return names;
}

OcpTrajectory parse_ocp_trajectory(const nlohmann::json& j, int nodes) {
  if (!j.is_object()) throw InputError("(top level): must be an object, not " + json_kind(j));
  OcpTrajectory t;
  const std::string kind = string_field(j, "kind");
  if (kind != "ocp_lgl")
    throw InputError(fmt::format("kind: \"{}\", but an OCP trajectory says \"ocp_lgl\" (a geometric trajectory "
                                 "is checked with a geometric spec)", printable_key(kind)));
  t.approach = string_field(j, "approach");
  bool known = false;
  for (const auto& a : ocp_trajectory_approaches()) known = known || a == t.approach;
  if (!known)
    throw InputError(fmt::format("approach: \"{}\" is not one of ocp_cold, ocp_warm, ipopt_cold, ipopt_warm",
                                 printable_key(t.approach)));
  t.status = string_field(j, "status");
  if (t.status.empty()) throw InputError("status: must be a word, not empty");
  t.iterations = count_field(j, "iterations");
  t.qp_iterations = count_field(j, "qp_iterations");
  t.solve_time_s = finite_number(required(j, "solve_time_s", ""), "solve_time_s");
  if (t.solve_time_s < 0) throw InputError(fmt::format("solve_time_s: {} is negative", t.solve_time_s));
  t.final_time = finite_number(required(j, "final_time", ""), "final_time");
  if (!(t.final_time > 0)) throw InputError(fmt::format("final_time: {} must be positive", t.final_time));
  t.cost = number_or_null(j, "cost");
  t.cost_eq3 = number_or_null(j, "cost_eq3");
  t.defect_max = number_or_null(j, "defect_max");
  if (t.defect_max < 0) throw InputError(fmt::format("defect_max: {} is negative (a maximum of |defects|)", t.defect_max));
  const nlohmann::json& points = required(j, "points", "");
  if (!points.is_array()) throw InputError("points: must be an array, not " + json_kind(points));
  if (points.size() != static_cast<std::size_t>(nodes) + 1)
    throw InputError(fmt::format("points: {} rows, but the spec's N = {} has {} LGL nodes (one row per node, "
                                 "node 0 the start)", points.size(), nodes, nodes + 1));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string path = element_path("points", i);
    if (!points[i].is_object()) throw InputError(path + ": must be an object, not " + json_kind(points[i]));
    OcpNode n;
    for (const PointField& f : trajectory_point_fields())
      n.*f.member = finite_number(required(points[i], f.name, path), field_path(path, f.name));
    t.nodes.push_back(n);
  }
  return t;
}

OcpTrajectory load_ocp_trajectory(const std::string& path, int nodes) {
  return load_json_with(path, [nodes](const nlohmann::json& j) { return parse_ocp_trajectory(j, nodes); });
}

nlohmann::json ocp_trajectory_to_json(const OcpTrajectory& t) {
  const auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  nlohmann::json points = nlohmann::json::array();
  for (const OcpNode& n : t.nodes) {
    nlohmann::json jp = nlohmann::json::object();
    for (const PointField& f : trajectory_point_fields()) jp[f.name] = number(n.*f.member);
    points.push_back(std::move(jp));
  }
  return {{"kind", "ocp_lgl"},         {"approach", t.approach},         {"status", t.status},
          {"iterations", t.iterations}, {"qp_iterations", t.qp_iterations}, {"solve_time_s", number(t.solve_time_s)},
          {"final_time", number(t.final_time)}, {"cost", number(t.cost)}, {"cost_eq3", number(t.cost_eq3)},
          {"defect_max", number(t.defect_max)}, {"points", std::move(points)}};
}

}  // namespace trajgen
