// Range checks of an OCP spec (docs/spec.md, "OCP spec"), in the order of
// the JSON, so the first bad field in reading order is the one reported.
// The parts shared with the geometric spec are its own checks (spec_parts.hpp).
#include <fmt/format.h>

#include "spec/ocp_spec.hpp"
#include "spec/range_checks.hpp"
#include "spec/spec_parts.hpp"

namespace trajgen {

void validate_ocp_spec(const OcpSpec& s) {
  validate_name(s.name);
  require_integer_within(s.nodes, kMinOcpNodes, kMaxOcpNodes, "nodes");
  validate_obstacle_counts(s.obstacle_capacity, s.obstacle_slots);
  validate_interval(s.final_time, "final_time");
  // t_f scales every derivative (dX/dtau = t_f/2 f): it must stay positive.
  require_positive(s.final_time.lo, "final_time.lo");
  require_within(s.final_time.hi, 0.0, kMaxFinalTime, "final_time.hi");
  validate_vehicle(s.vehicle);
  validate_state_bounds(s.state_bounds);
  validate_control_bounds(s.control_bounds);
  require_at_least(s.weights.beta, 0.0, "weights.beta");
  require_at_least(s.weights.eta, 0.0, "weights.eta");
  require_at_least(s.weights.robustness, 0.0, "weights.robustness");
  require_positive(s.clearance, "clearance");
  require_within(s.standoff, 0.0, kMaxStandoff, "standoff");
  validate_turn_margin(s.turn_margin, s.vehicle, s.state_bounds, s.control_bounds);
  validate_qp_settings(s.qp);
  validate_scp_core(s.scp.max_iterations, s.scp.trust_radius, s.scp.penalty, s.scp.tolerance);
  // In the states' units per unit of tau; 1e-3 is loose already (docs/ocp.md).
  require_within(s.scp.defect_tolerance, 1e-14, 1e-3, "scp.defect_tolerance");
}

}  // namespace trajgen
