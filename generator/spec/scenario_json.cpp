// Scenario <-> JSON (formats.md, "Scenario"); ranges in validate_scenario().
#include <fmt/format.h>

#include "spec/json_file.hpp"
#include "spec/json_reader.hpp"
#include "spec/scenario.hpp"

namespace trajgen {
namespace {

Obstacle read_obstacle(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"center", "semi_axes", "exponents", "velocity"});
  Obstacle o;
  o.center = r.number_triple("center");
  o.semi_axes = r.number_triple("semi_axes");
  o.exponents = r.number_triple("exponents");
  if (r.has("velocity")) {
    JsonObjectReader v(r.object("velocity"), r.path_of("velocity"), {"speed", "heading", "path_angle"});
    o.moving = true;
    o.speed = v.number("speed");
    o.heading = v.number("heading");
    o.path_angle = v.number("path_angle");
  }
  return o;
}

nlohmann::json triple_json(const std::array<double, 3>& a) { return nlohmann::json::array({a[0], a[1], a[2]}); }

}  // namespace

Scenario parse_scenario(const nlohmann::json& j, const Spec* spec) {
  JsonObjectReader r(j, "", {"start", "goal", "reference", "obstacles"});
  Scenario s;
  {
    JsonObjectReader start(r.object("start"), "start", {"x", "y", "z", "v", "gamma", "psi"});
    s.x0 = start.number("x");
    s.y0 = start.number("y");
    s.z0 = start.number("z");
    s.v0 = start.number("v");
    s.gamma0 = start.number("gamma");
    s.psi0 = start.number("psi");
  }
  {
    JsonObjectReader goal(r.object("goal"), "goal", {"x", "y", "z"});
    s.xg = goal.number("x");
    s.yg = goal.number("y");
    s.zg = goal.number("z");
  }
  {
    JsonObjectReader reference(r.object("reference"), "reference", {"y", "z"});
    s.y_ref = reference.number("y");
    s.z_ref = reference.number("z");
  }
  const nlohmann::json& obstacles = r.array("obstacles");
  // Refused before any obstacle is read (validate_scenario checks the same).
  if (obstacles.size() > kMaxScenarioObstacles)
    throw InputError(fmt::format("obstacles: {} obstacles, more than the limit of {}", obstacles.size(),
                                 kMaxScenarioObstacles));
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    s.obstacles.push_back(read_obstacle(obstacles[k], element_path("obstacles", k)));
  validate_scenario(s, spec);
  return s;
}

Scenario load_scenario(const std::string& path, const Spec* spec) {
  return load_json_with(path, [spec](const nlohmann::json& j) { return parse_scenario(j, spec); });
}

nlohmann::json scenario_to_json(const Scenario& s) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (const Obstacle& o : s.obstacles) {
    nlohmann::json jo = {
        {"center", triple_json(o.center)}, {"semi_axes", triple_json(o.semi_axes)}, {"exponents", triple_json(o.exponents)}};
    if (o.moving) jo["velocity"] = {{"speed", o.speed}, {"heading", o.heading}, {"path_angle", o.path_angle}};
    obstacles.push_back(jo);
  }
  return {
      {"start", {{"x", s.x0}, {"y", s.y0}, {"z", s.z0}, {"v", s.v0}, {"gamma", s.gamma0}, {"psi", s.psi0}}},
      {"goal", {{"x", s.xg}, {"y", s.yg}, {"z", s.zg}}},
      {"reference", {{"y", s.y_ref}, {"z", s.z_ref}}},
      {"obstacles", obstacles},
  };
}

}  // namespace trajgen
