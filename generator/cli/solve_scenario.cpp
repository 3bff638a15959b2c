#include "cli/solve_scenario.hpp"

#include <chrono>
#include <vector>

namespace trajgen {

namespace {

tg_obstacle to_c(const Obstacle& o) {
  tg_obstacle c{};
  const auto v = o.velocity();
  for (int k = 0; k < 3; ++k) {
    c.center[k] = o.center[k];
    c.semi_axes[k] = o.semi_axes[k];
    c.exponents[k] = o.exponents[k];
    c.velocity[k] = o.moving ? v[k] : 0.0;
  }
  return c;
}

TrajectoryPoint from_c(const tg_point& p) {
  TrajectoryPoint t;
  t.t = p.t; t.x = p.x; t.y = p.y; t.z = p.z; t.v = p.v; t.gamma = p.gamma; t.psi = p.psi;
  t.a = p.a; t.omega_gamma = p.omega_gamma; t.omega_psi = p.omega_psi;
  t.thrust = p.thrust; t.bank = p.bank; t.alpha = p.alpha;
  return t;
}

}  // namespace

Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          QpDumper* dumper) {
  std::vector<tg_obstacle> obstacles;
  for (const auto& o : scenario.obstacles) obstacles.push_back(to_c(o));
  tg_scenario sc{};
  sc.start[0] = scenario.x0; sc.start[1] = scenario.y0; sc.start[2] = scenario.z0;
  sc.start[3] = scenario.v0; sc.start[4] = scenario.gamma0; sc.start[5] = scenario.psi0;
  sc.goal[0] = scenario.xg; sc.goal[1] = scenario.yg; sc.goal[2] = scenario.zg;
  sc.reference[0] = scenario.y_ref; sc.reference[1] = scenario.z_ref;
  sc.n_obstacles = static_cast<int>(obstacles.size());
  sc.obstacles = obstacles.empty() ? nullptr : obstacles.data();

  std::vector<tg_point> points(static_cast<size_t>(runtime.points() + 2));
  tg_solve_info info{};
  const auto t0 = std::chrono::steady_clock::now();
  const int status = runtime.solve(&sc, points.data(), &info,
                                   dumper ? &QpDumper::observe : nullptr, dumper);
  const auto t1 = std::chrono::steady_clock::now();

  Trajectory traj;
  traj.status = runtime.status_name(status);
  traj.iterations = info.iterations;
  traj.solve_time_s = std::chrono::duration<double>(t1 - t0).count();
  traj.cost = info.cost;
  for (const auto& p : points) traj.points.push_back(from_c(p));
  traj.extra["qp_iterations"] = info.qp_iterations;
  traj.extra["max_violation"] = info.max_violation;
  return traj;
}

}  // namespace trajgen
