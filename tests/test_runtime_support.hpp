// Shared by tests/test_runtime_*.cpp: host scenario -> C scenario, C points
// -> Trajectory, and one solve + independent verification.
#pragma once
#include <vector>
#include "spec/scenario.hpp"
#include "spec/spec.hpp"
#include "spec/trajectory.hpp"
#include "verify/verifier.hpp"
extern "C" {
#include "tg_model.h"
#include "tg_runtime.h"
}

namespace rt_test {

struct CScenario {
  std::vector<tg_obstacle> obstacles;
  tg_scenario sc{};
};

inline CScenario to_c(const trajgen::Scenario& s) {
  CScenario c;
  for (const auto& o : s.obstacles) {
    tg_obstacle t{};
    const auto vel = o.velocity();
    for (int k = 0; k < 3; ++k) {
      t.center[k] = o.center[k];
      t.semi_axes[k] = o.semi_axes[k];
      t.exponents[k] = o.exponents[k];
      t.velocity[k] = o.moving ? vel[k] : 0.0;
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
  c.sc.obstacles = c.obstacles.data();
  return c;
}

inline trajgen::Trajectory to_trajectory(const std::vector<tg_point>& pts, const tg_solve_info& info) {
  trajgen::Trajectory t;
  t.status = tg_status_name(info.status);
  t.iterations = info.iterations;
  t.cost = info.cost;
  for (const auto& p : pts) {
    trajgen::TrajectoryPoint q;
    q.t = p.t; q.x = p.x; q.y = p.y; q.z = p.z; q.v = p.v; q.gamma = p.gamma; q.psi = p.psi;
    q.a = p.a; q.omega_gamma = p.omega_gamma; q.omega_psi = p.omega_psi;
    q.thrust = p.thrust; q.bank = p.bank; q.alpha = p.alpha;
    t.points.push_back(q);
  }
  return t;
}

inline trajgen::Spec default_spec() {
  trajgen::Spec s;
  s.name = "ascent_n30";
  return s;
}

}  // namespace rt_test
