// The runtime's vehicle (tg_types.h) from a spec's vehicle and control
// bounds: what control recovery (tg_recover.h) reads, for both Ipopt peers.
#pragma once
#include "spec/spec.hpp"

extern "C" {
#include "tg_types.h"
}

namespace trajgen::ipopt {

inline tg_vehicle runtime_vehicle(const Vehicle& v, const ControlBounds& b) {
  return tg_vehicle{v.mass, v.air_density, v.wing_area, v.gravity, v.cd0, v.induced_drag_factor(), v.cl_alpha,
                    b.alpha.hi, b.bank.hi, b.thrust.hi};
}

}  // namespace trajgen::ipopt
