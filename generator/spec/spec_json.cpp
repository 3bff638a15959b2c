// Spec <-> JSON. The JSON mirrors the structs of spec.hpp field by field
// (snake_case), every field required; ranges are checked by validate_spec().
#include <fmt/format.h>

#include "spec/json_file.hpp"
#include "spec/json_reader.hpp"
#include "spec/spec.hpp"
#include "spec/spec_parts.hpp"

namespace trajgen {

Interval read_interval(JsonObjectReader& parent, const std::string& key) {
  JsonObjectReader r(parent.object(key), parent.path_of(key), {"lo", "hi"});
  Interval out;
  out.lo = r.number("lo");
  out.hi = r.number("hi");
  return out;
}

Vehicle read_vehicle(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path,
                     {"mass", "air_density", "wing_area", "gravity", "cd0", "wingspan", "oswald_efficiency", "cl_alpha"});
  Vehicle v;
  v.mass = r.number("mass");
  v.air_density = r.number("air_density");
  v.wing_area = r.number("wing_area");
  v.gravity = r.number("gravity");
  v.cd0 = r.number("cd0");
  v.wingspan = r.number("wingspan");
  v.oswald_efficiency = r.number("oswald_efficiency");
  v.cl_alpha = r.number("cl_alpha");
  return v;
}

StateBounds read_state_bounds(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"x", "y", "z", "v", "gamma", "psi"});
  StateBounds b;
  b.x = read_interval(r, "x");
  b.y = read_interval(r, "y");
  b.z = read_interval(r, "z");
  b.v = read_interval(r, "v");
  b.gamma = read_interval(r, "gamma");
  b.psi = read_interval(r, "psi");
  return b;
}

ControlBounds read_control_bounds(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"alpha", "bank", "thrust"});
  ControlBounds b;
  b.alpha = read_interval(r, "alpha");
  b.bank = read_interval(r, "bank");
  b.thrust = read_interval(r, "thrust");
  return b;
}

QpSettings read_qp(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"max_iterations", "tolerance"});
  QpSettings q;
  q.max_iterations = r.integer("max_iterations");
  q.tolerance = r.number("tolerance");
  return q;
}

namespace {

Weights read_weights(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"kappa", "beta", "eta", "robustness"});
  Weights w;
  w.kappa = r.number("kappa");
  w.beta = r.number("beta");
  w.eta = r.number("eta");
  w.robustness = r.number("robustness");
  return w;
}

ScpSettings read_scp(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"max_iterations", "trust_radius", "penalty", "tolerance"});
  ScpSettings s;
  s.max_iterations = r.integer("max_iterations");
  s.trust_radius = r.number("trust_radius");
  s.penalty = r.number("penalty");
  s.tolerance = r.number("tolerance");
  return s;
}

}  // namespace

nlohmann::json interval_json(const Interval& i) { return {{"lo", i.lo}, {"hi", i.hi}}; }

nlohmann::json vehicle_json(const Vehicle& v) {
  return {{"mass", v.mass},
          {"air_density", v.air_density},
          {"wing_area", v.wing_area},
          {"gravity", v.gravity},
          {"cd0", v.cd0},
          {"wingspan", v.wingspan},
          {"oswald_efficiency", v.oswald_efficiency},
          {"cl_alpha", v.cl_alpha}};
}

nlohmann::json state_bounds_json(const StateBounds& b) {
  return {{"x", interval_json(b.x)},         {"y", interval_json(b.y)},
          {"z", interval_json(b.z)},         {"v", interval_json(b.v)},
          {"gamma", interval_json(b.gamma)}, {"psi", interval_json(b.psi)}};
}

nlohmann::json control_bounds_json(const ControlBounds& c) {
  return {{"alpha", interval_json(c.alpha)}, {"bank", interval_json(c.bank)}, {"thrust", interval_json(c.thrust)}};
}

SpecKind spec_kind(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("kind")) return SpecKind::geometric;
  const nlohmann::json& k = j.at("kind");
  if (!k.is_string()) throw InputError("kind: must be a string, not " + json_kind(k));
  const std::string name = k.get<std::string>();
  if (name == "geometric") return SpecKind::geometric;
  if (name == "ocp_lgl") return SpecKind::ocp_lgl;
  throw InputError(fmt::format("kind: unknown spec kind \"{}\" (known: \"geometric\", the default, and \"ocp_lgl\")",
                               printable_key(name)));
}

SpecKind load_spec_kind(const std::string& path) { return load_json_with(path, spec_kind); }

Spec parse_spec(const nlohmann::json& j) {
  // Before the fields: an OCP spec's fields are not this kind's, and "nodes:
  // unknown field" would not say what is wrong.
  if (spec_kind(j) == SpecKind::ocp_lgl)
    throw InputError(
        "kind: \"ocp_lgl\" is an optimal-control spec, and this needs a geometric one; this use of "
        "ocp_lgl specs is not implemented yet, only `trajgen generate`, `solve`, `refine` and `check` "
        "take one (docs/ocp.md)");
  JsonObjectReader r(j, "",
                     {"kind", "name", "points", "obstacle_capacity", "obstacle_slots", "segment_slots", "vehicle", "state_bounds", "control_bounds", "weights",
                      "clearance", "standoff", "turn_margin", "qp", "scp"});
  Spec s;
  s.name = r.string("name");
  s.points = r.integer("points");
  s.obstacle_capacity = r.integer("obstacle_capacity");
  s.obstacle_slots = r.integer("obstacle_slots");
  s.segment_slots = r.integer("segment_slots");
  s.vehicle = read_vehicle(r.object("vehicle"), "vehicle");
  s.state_bounds = read_state_bounds(r.object("state_bounds"), "state_bounds");
  s.control_bounds = read_control_bounds(r.object("control_bounds"), "control_bounds");
  s.weights = read_weights(r.object("weights"), "weights");
  s.clearance = r.number("clearance");
  s.standoff = r.number("standoff");
  s.turn_margin = r.number("turn_margin");
  s.qp = read_qp(r.object("qp"), "qp");
  s.scp = read_scp(r.object("scp"), "scp");
  validate_spec(s);
  return s;
}

Spec load_spec(const std::string& path) { return load_json_with(path, parse_spec); }

nlohmann::json spec_to_json(const Spec& s) {
  return {
      {"name", s.name},
      {"points", s.points},
      {"obstacle_capacity", s.obstacle_capacity},
      {"obstacle_slots", s.obstacle_slots},
      {"segment_slots", s.segment_slots},
      {"vehicle", vehicle_json(s.vehicle)},
      {"state_bounds", state_bounds_json(s.state_bounds)},
      {"control_bounds", control_bounds_json(s.control_bounds)},
      {"weights",
       {{"kappa", s.weights.kappa},
        {"beta", s.weights.beta},
        {"eta", s.weights.eta},
        {"robustness", s.weights.robustness}}},
      {"clearance", s.clearance},
      {"standoff", s.standoff},
      {"turn_margin", s.turn_margin},
      {"qp", {{"max_iterations", s.qp.max_iterations}, {"tolerance", s.qp.tolerance}}},
      {"scp",
       {{"max_iterations", s.scp.max_iterations},
        {"trust_radius", s.scp.trust_radius},
        {"penalty", s.scp.penalty},
        {"tolerance", s.scp.tolerance}}},
  };
}

}  // namespace trajgen
