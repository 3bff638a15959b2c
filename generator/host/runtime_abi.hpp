// Host values <-> the runtime's C ABI (runtime/tg_types.h): the one place a
// Scenario becomes a tg_scenario and a tg_point a TrajectoryPoint. Header
// only, so the runtime's tests and the micro benchmarks share it too.
#pragma once
#include <vector>

#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"

extern "C" {
#include "tg_types.h"
}

namespace trajgen {

// A tg_scenario with the obstacle array it points into. Moving keeps the
// pointer valid (the vector's buffer moves with it); copying would not.
struct CScenario {
  std::vector<tg_obstacle> obstacles;
  tg_scenario sc{};
  CScenario() = default;
  CScenario(CScenario&&) = default;
  CScenario& operator=(CScenario&&) = default;
  CScenario(const CScenario&) = delete;
  CScenario& operator=(const CScenario&) = delete;
};

inline CScenario to_c_scenario(const Scenario& s) {
  CScenario c;
  for (const Obstacle& o : s.obstacles) {
    tg_obstacle t{};
    const auto v = o.velocity();
    for (int k = 0; k < 3; ++k) {
      t.center[k] = o.center[k];
      t.semi_axes[k] = o.semi_axes[k];
      t.exponents[k] = o.exponents[k];
      t.velocity[k] = o.moving ? v[k] : 0.0;
    }
    c.obstacles.push_back(t);
  }
  const double start[6] = {s.x0, s.y0, s.z0, s.v0, s.gamma0, s.psi0};
  for (int k = 0; k < 6; ++k) c.sc.start[k] = start[k];
  c.sc.goal[0] = s.xg;
  c.sc.goal[1] = s.yg;
  c.sc.goal[2] = s.zg;
  c.sc.reference[0] = s.y_ref;
  c.sc.reference[1] = s.z_ref;
  c.sc.n_obstacles = static_cast<int>(c.obstacles.size());
  c.sc.obstacles = c.obstacles.empty() ? nullptr : c.obstacles.data();
  return c;
}

// tg_solve_info.flown_status as a word (runtime/tg_runtime.h, TG_FLOWN_*):
// what `trajgen solve` writes as "flown" beside the status.
inline const char* flown_status_word(int flown_status) {
  switch (flown_status) {
    case 0: return "unchecked";
    case 1: return "clear";
    case 2: return "near";
    case 3: return "enters";
    case 4: return "broke_down";
    default: return "unknown";
  }
}

inline TrajectoryPoint from_c_point(const tg_point& p) {
  TrajectoryPoint t;
  t.t = p.t; t.x = p.x; t.y = p.y; t.z = p.z; t.v = p.v; t.gamma = p.gamma; t.psi = p.psi;
  t.a = p.a; t.omega_gamma = p.omega_gamma; t.omega_psi = p.omega_psi;
  t.thrust = p.thrust; t.bank = p.bank; t.alpha = p.alpha;
  return t;
}

// The inverse: a trajectory's point as the runtime's (the OCP's warm start).
inline tg_point to_c_point(const TrajectoryPoint& p) {
  tg_point t{};
  t.t = p.t; t.x = p.x; t.y = p.y; t.z = p.z; t.v = p.v; t.gamma = p.gamma; t.psi = p.psi;
  t.a = p.a; t.omega_gamma = p.omega_gamma; t.omega_psi = p.omega_psi;
  t.thrust = p.thrust; t.bank = p.bank; t.alpha = p.alpha;
  return t;
}

}  // namespace trajgen
