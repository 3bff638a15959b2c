// OCP spec <-> JSON (ocp_spec.hpp): the JSON mirrors the struct field by
// field, every field required; ranges are checked by validate_ocp_spec().
#include <fmt/format.h>

#include "spec/json_file.hpp"
#include "spec/json_reader.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/spec_parts.hpp"

namespace trajgen {
namespace {

OcpWeights read_ocp_weights(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"beta", "eta", "robustness"});
  OcpWeights w;
  w.beta = r.number("beta");
  w.eta = r.number("eta");
  w.robustness = r.number("robustness");
  return w;
}

OcpScpSettings read_ocp_scp(const nlohmann::json& j, const std::string& path) {
  JsonObjectReader r(j, path, {"max_iterations", "trust_radius", "penalty", "tolerance", "defect_tolerance"});
  OcpScpSettings s;
  s.max_iterations = r.integer("max_iterations");
  s.trust_radius = r.number("trust_radius");
  s.penalty = r.number("penalty");
  s.tolerance = r.number("tolerance");
  s.defect_tolerance = r.number("defect_tolerance");
  return s;
}

}  // namespace

OcpSpec parse_ocp_spec(const nlohmann::json& j) {
  // The kind first: the other fields mean something else in the other kind,
  // and "points: unknown field" would not say what is wrong.
  if (j.is_object()) {
    if (!j.contains("kind"))
      throw InputError("kind: missing (required field; without it a spec is a geometric one)");
    if (spec_kind(j) != SpecKind::ocp_lgl)
      throw InputError("kind: must be \"ocp_lgl\" for an optimal-control spec (got \"geometric\")");
  }
  JsonObjectReader r(j, "",
                     {"kind", "name", "nodes", "obstacle_capacity", "obstacle_slots", "final_time", "vehicle",
                      "state_bounds", "control_bounds", "weights", "clearance", "standoff", "turn_margin", "qp",
                      "scp"});
  OcpSpec s;
  s.name = r.string("name");
  s.nodes = r.integer("nodes");
  s.obstacle_capacity = r.integer("obstacle_capacity");
  s.obstacle_slots = r.integer("obstacle_slots");
  s.final_time = read_interval(r, "final_time");
  s.vehicle = read_vehicle(r.object("vehicle"), "vehicle");
  s.state_bounds = read_state_bounds(r.object("state_bounds"), "state_bounds");
  s.control_bounds = read_control_bounds(r.object("control_bounds"), "control_bounds");
  s.weights = read_ocp_weights(r.object("weights"), "weights");
  s.clearance = r.number("clearance");
  s.standoff = r.number("standoff");
  s.turn_margin = r.number("turn_margin");
  s.qp = read_qp(r.object("qp"), "qp");
  s.scp = read_ocp_scp(r.object("scp"), "scp");
  validate_ocp_spec(s);
  return s;
}

OcpSpec load_ocp_spec(const std::string& path) { return load_json_with(path, parse_ocp_spec); }

nlohmann::json ocp_spec_to_json(const OcpSpec& s) {
  return {
      {"kind", "ocp_lgl"},
      {"name", s.name},
      {"nodes", s.nodes},
      {"obstacle_capacity", s.obstacle_capacity},
      {"obstacle_slots", s.obstacle_slots},
      {"final_time", interval_json(s.final_time)},
      {"vehicle", vehicle_json(s.vehicle)},
      {"state_bounds", state_bounds_json(s.state_bounds)},
      {"control_bounds", control_bounds_json(s.control_bounds)},
      {"weights", {{"beta", s.weights.beta}, {"eta", s.weights.eta}, {"robustness", s.weights.robustness}}},
      {"clearance", s.clearance},
      {"standoff", s.standoff},
      {"turn_margin", s.turn_margin},
      {"qp", {{"max_iterations", s.qp.max_iterations}, {"tolerance", s.qp.tolerance}}},
      {"scp",
       {{"max_iterations", s.scp.max_iterations},
        {"trust_radius", s.scp.trust_radius},
        {"penalty", s.scp.penalty},
        {"tolerance", s.scp.tolerance},
        {"defect_tolerance", s.scp.defect_tolerance}}},
  };
}

}  // namespace trajgen
