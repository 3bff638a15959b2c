#include "spec/ocp_geometric_view.hpp"

namespace trajgen {

Spec geometric_view(const OcpSpec& s) {
  Spec g;
  g.name = s.name;
  g.obstacle_capacity = s.obstacle_capacity;
  g.obstacle_slots = s.obstacle_slots;
  g.vehicle = s.vehicle;
  g.state_bounds = s.state_bounds;
  g.control_bounds = s.control_bounds;
  g.weights.beta = s.weights.beta;
  g.weights.eta = s.weights.eta;
  g.weights.robustness = s.weights.robustness;
  g.clearance = s.clearance;
  g.standoff = s.standoff;
  g.turn_margin = s.turn_margin;
  g.qp = s.qp;
  return g;
}

}  // namespace trajgen
