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
  return solve_scenario(runtime, scenario, runtime.default_settings(), dumper);
}

Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          const tg_scp_settings& settings, QpDumper* dumper) {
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
  const int status = runtime.solve(&sc, settings, points.data(), &info,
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

tg_scp_settings settings_from_args(const RuntimeLibrary& runtime, const ParsedArgs& args) {
  tg_scp_settings settings = runtime.default_settings();
  auto whole_number = [&](const std::string& option, int lo, int hi) {
    const std::string text = args.value(option);
    size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || text.empty() || value < lo || value > hi)
      throw UsageError(option + " takes a whole number from " + std::to_string(lo) + " to " +
                       std::to_string(hi) + " (got '" + text + "')");
    return value;
  };
  if (args.has("--cost-passes")) settings.cost_passes = whole_number("--cost-passes", 0, 8);
  if (args.has("--max-iterations")) settings.max_iterations = whole_number("--max-iterations", 1, 1000);
  return settings;
}

}  // namespace trajgen
