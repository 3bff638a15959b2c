// The parts of an OCP spec that mean what they mean in a geometric spec
// (the vehicle, the state and control bounds, epsilon_s, the standoff,
// epsilon_c, the obstacle capacity), as a Spec, so that the code written for
// those parts takes an OCP spec too: the scenario's checks against the spec
// (load_scenario), the verifier's flight model (Eq. 1, Eq. 9, Table 4) and
// the plot. The geometric-only fields (points, segment slots, kappa, the SCP
// settings) keep their defaults and mean nothing here.
#pragma once
#include "spec/ocp_spec.hpp"
#include "spec/spec.hpp"

namespace trajgen {

Spec geometric_view(const OcpSpec& s);

}  // namespace trajgen
