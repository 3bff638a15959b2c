// The parts two spec kinds share (the geometric spec, spec.hpp, and the
// optimal-control spec, ocp_spec.hpp): readers of the common objects and
// their range checks, so that a vehicle or a set of bounds is read and
// judged the same way, with the same messages, in either kind.
#pragma once
#include <string>
#include <nlohmann/json.hpp>

#include "spec/json_reader.hpp"
#include "spec/spec.hpp"

namespace trajgen {

// Readers: every field required, unknown ones refused (json_reader.hpp).
Interval read_interval(JsonObjectReader& parent, const std::string& key);
Vehicle read_vehicle(const nlohmann::json& j, const std::string& path);
StateBounds read_state_bounds(const nlohmann::json& j, const std::string& path);
ControlBounds read_control_bounds(const nlohmann::json& j, const std::string& path);
QpSettings read_qp(const nlohmann::json& j, const std::string& path);
nlohmann::json interval_json(const Interval& i);
nlohmann::json vehicle_json(const Vehicle& v);
nlohmann::json state_bounds_json(const StateBounds& b);
nlohmann::json control_bounds_json(const ControlBounds& c);

// Range checks, throwing InputError "<path>: <reason>".
void validate_name(const std::string& name);
void validate_interval(const Interval& i, const std::string& path);
void validate_vehicle(const Vehicle& v);
void validate_state_bounds(const StateBounds& b);
void validate_control_bounds(const ControlBounds& c);
// The two limits on turn_margin (epsilon_c of Table 4), spec.hpp.
double turn_margin_gravity_limit(const Vehicle& v, const StateBounds& b);
double turn_margin_lift_limit(const Vehicle& v, const StateBounds& b, const ControlBounds& c);
void validate_turn_margin(double turn_margin, const Vehicle& v, const StateBounds& b, const ControlBounds& c);
// The obstacle counts: capacity 0..kMaxObstacleCapacity, slots 1..min(capacity, 32)
// (0 only when the capacity is 0).
void validate_obstacle_counts(int capacity, int slots);
void validate_qp_settings(const QpSettings& q);
// The SCP settings both spec kinds have (the runtime's settings check,
// tg_scp.c bad_settings, has the same upper limits).
void validate_scp_core(int max_iterations, double trust_radius, double penalty, double tolerance);

}  // namespace trajgen
