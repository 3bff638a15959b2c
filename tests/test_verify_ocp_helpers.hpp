// Shared by the tests of the OCP check: OCP trajectories built by hand from
// flights whose answers are known, sampled at the LGL nodes of the spec's N.
#pragma once
#include <cmath>
#include <functional>
#include <string>

#include "ocp/lgl.hpp"
#include "spec/ocp_geometric_view.hpp"
#include "spec/ocp_spec.hpp"
#include "spec/ocp_trajectory.hpp"
#include "spec/scenario.hpp"
#include "verify/flight_model.hpp"

namespace ocp_test {

// problems/ocp_n30.json with N = n.
inline trajgen::OcpSpec spec_with(int n) {
  trajgen::OcpSpec s = trajgen::load_ocp_spec(std::string(TRAJGEN_SOURCE_DIR) + "/problems/ocp_n30.json");
  s.nodes = n;
  return s;
}

// The flight's state and simplified controls at time t.
struct Sample {
  double x, y, z, v, gamma, psi, a, omega_gamma, omega_psi;
};
using Flight = std::function<Sample(double t)>;

// Node i at t_f (tau_i + 1)/2; thrust, bank, alpha by Eq. 9 inverted at the
// node's own state (what the file format says a solver writes).
inline trajgen::OcpTrajectory sample_flight(const trajgen::OcpSpec& spec, double tf, const Flight& flight) {
  const trajgen::ocp::LglGrid grid = trajgen::ocp::lgl_grid(spec.nodes);
  const trajgen::FlightModel model(trajgen::geometric_view(spec));
  trajgen::OcpTrajectory tr;
  tr.approach = "ocp_cold";
  tr.status = "feasible";
  tr.iterations = 3;
  tr.qp_iterations = 40;
  tr.solve_time_s = 0.01;
  tr.final_time = tf;
  tr.cost = tr.cost_eq3 = 0;
  tr.defect_max = 0;
  for (int i = 0; i <= spec.nodes; ++i) {
    const double t = tf * (grid.nodes[i] + 1.0) / 2.0;
    const Sample s = flight(t);
    trajgen::OcpNode n{t, s.x, s.y, s.z, s.v, s.gamma, s.psi, s.a, s.omega_gamma, s.omega_psi, 0, 0, 0};
    trajgen::OriginalControls u;
    model.invert(s.v, s.gamma, {s.a, s.omega_gamma, s.omega_psi}, u);
    n.thrust = u.thrust;
    n.bank = u.bank;
    n.alpha = u.alpha;
    tr.nodes.push_back(n);
  }
  return tr;
}

// Straight level flight along +x at the scenario's start speed, from its
// start to its goal (the paper's: (0, 0, 10) to (100, 0, 10) at 8 m/s): the
// states are of degree <= 1 in t, U = 0, so every defect is 0 up to rounding.
inline trajgen::OcpTrajectory straight_level(const trajgen::OcpSpec& spec, const trajgen::Scenario& sc) {
  const double v = sc.v0, tf = (sc.xg - sc.x0) / v;
  return sample_flight(spec, tf, [&](double t) {
    return Sample{sc.x0 + v * t, sc.y0, sc.z0, v, 0, 0, 0, 0, 0};
  });
}

// A level turn at constant rate w and speed v from the origin heading +x:
// x = (v/w) sin(w t), y = (v/w)(1 - cos(w t)), psi = w t (docs/ocp.md's).
inline trajgen::OcpTrajectory steady_turn(const trajgen::OcpSpec& spec, double v, double w, double tf) {
  return sample_flight(spec, tf, [&](double t) {
    return Sample{v / w * std::sin(w * t), v / w * (1 - std::cos(w * t)), 10, v, 0, w * t, 0, 0, w};
  });
}

inline trajgen::Scenario turn_scenario(double v, double w, double tf) {
  trajgen::Scenario sc;
  sc.v0 = v;
  sc.xg = v / w * std::sin(w * tf);
  sc.yg = v / w * (1 - std::cos(w * tf));
  sc.zg = 10;
  return sc;
}

}  // namespace ocp_test
