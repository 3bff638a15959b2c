// Trajectory <-> JSON (formats.md, "Trajectory"). Readers of trajectories
// ignore unknown fields (kept in Trajectory::extra at the top level).
// JSON has no NaN/Inf: nlohmann writes them as null, and null reads back as NaN.
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "spec/json_file.hpp"
#include "spec/json_reader.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {
namespace {

constexpr const char* kTopFields[] = {"status", "iterations", "solve_time_s", "cost", "points"};

const nlohmann::json& required(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(field_path(path, key) + ": missing (required field)");
  return *it;
}

double number_or_null(const nlohmann::json& j, const std::string& path) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_number()) throw InputError(fmt::format("{}: must be a number or null, not {}", path, json_kind(j)));
  return j.get<double>();
}

}  // namespace

const std::vector<PointField>& trajectory_point_fields() {
  static const std::vector<PointField> fields = {
      {"t", &TrajectoryPoint::t},           {"x", &TrajectoryPoint::x},
      {"y", &TrajectoryPoint::y},           {"z", &TrajectoryPoint::z},
      {"v", &TrajectoryPoint::v},           {"gamma", &TrajectoryPoint::gamma},
      {"psi", &TrajectoryPoint::psi},       {"a", &TrajectoryPoint::a},
      {"omega_gamma", &TrajectoryPoint::omega_gamma}, {"omega_psi", &TrajectoryPoint::omega_psi},
      {"thrust", &TrajectoryPoint::thrust}, {"bank", &TrajectoryPoint::bank},
      {"alpha", &TrajectoryPoint::alpha},
  };
  return fields;
}

nlohmann::json trajectory_to_json(const Trajectory& t) {
  nlohmann::json points = nlohmann::json::array();
  for (const TrajectoryPoint& p : t.points) {
    nlohmann::json jp = nlohmann::json::object();
    for (const PointField& f : trajectory_point_fields()) jp[f.name] = p.*f.member;
    points.push_back(std::move(jp));
  }
  // Extra fields first, so the required ones win over a clash of names.
  nlohmann::json j = t.extra.is_object() ? t.extra : nlohmann::json::object();
  j["status"] = t.status;
  j["iterations"] = t.iterations;
  j["solve_time_s"] = t.solve_time_s;
  j["cost"] = t.cost;
  j["points"] = std::move(points);
  return j;
}

Trajectory parse_trajectory(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("(top level): must be an object, not " + json_kind(j));
  Trajectory t;
  const nlohmann::json& status = required(j, "status", "");
  if (!status.is_string()) throw InputError("status: must be a string, not " + json_kind(status));
  t.status = status.get<std::string>();
  const nlohmann::json& iterations = required(j, "iterations", "");
  if (!iterations.is_number_integer() || iterations.get<long long>() < 0 ||
      iterations.get<long long>() > std::numeric_limits<int>::max())
    throw InputError("iterations: must be a non-negative integer, not " + iterations.dump());
  t.iterations = iterations.get<int>();
  t.solve_time_s = number_or_null(required(j, "solve_time_s", ""), "solve_time_s");
  t.cost = number_or_null(required(j, "cost", ""), "cost");
  const nlohmann::json& points = required(j, "points", "");
  if (!points.is_array()) throw InputError("points: must be an array, not " + json_kind(points));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string path = element_path("points", i);
    if (!points[i].is_object()) throw InputError(path + ": must be an object, not " + json_kind(points[i]));
    TrajectoryPoint p;
    for (const PointField& f : trajectory_point_fields())
      p.*f.member = number_or_null(required(points[i], f.name, path), field_path(path, f.name));
    t.points.push_back(p);
  }
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* name : kTopFields) known = known || item.key() == name;
    if (!known) t.extra[item.key()] = item.value();
  }
  return t;
}

Trajectory load_trajectory(const std::string& path) { return load_json_with(path, parse_trajectory); }

}  // namespace trajgen
