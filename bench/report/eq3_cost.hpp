// The paper's comparison cost, Eq. 3 with Table-5 weights (w = 0.5, beta = 2,
// eta = 2), integrated along the piecewise trajectory that the points
// describe: segment i is flown in a straight line from P_{i-1} to P_i at
// constant acceleration (Eqs. 12-13, 16; v_{N+1} := v_N), so at time
// tau in [0, delta t_i] the distance along it is s = v_{i-1} tau + a_i tau^2 / 2
// and the clock reads t_{i-1} + tau (moving obstacles where they are then).
// Each segment's integral is a composite 5-point Gauss-Legendre rule on 16
// equal sub-intervals of [0, delta t_i] (exact for polynomials of degree 9 per
// sub-interval; the integrand is smooth away from obstacles).
// The robustness term is evaluated as it is: a segment that cuts deep into an
// obstacle between two clear points can make the cost huge or infinite.
#pragma once
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"

namespace trajgen::bench {

struct Eq3Weights {
  double robustness = 0.5;  // w
  double beta = 2.0;
  double eta = 2.0;
};

double eq3_cost(const Scenario& scenario, const Trajectory& trajectory, const Eq3Weights& weights = {});

}  // namespace trajgen::bench
