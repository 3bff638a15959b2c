#include "cli/solve_scenario.hpp"

#include <chrono>
#include <vector>

#include "cli/runtime_abi.hpp"

namespace trajgen {

Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          QpDumper* dumper) {
  return solve_scenario(runtime, scenario, runtime.default_settings(), dumper);
}

Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          const tg_scp_settings& settings, QpDumper* dumper) {
  const CScenario c = to_c_scenario(scenario);

  std::vector<tg_point> points(static_cast<size_t>(runtime.points() + 2));
  tg_solve_info info{};
  const auto t0 = std::chrono::steady_clock::now();
  const int status = runtime.solve(&c.sc, settings, points.data(), &info,
                                   dumper ? &QpDumper::observe : nullptr, dumper);
  const auto t1 = std::chrono::steady_clock::now();

  Trajectory traj;
  traj.status = runtime.status_name(status);
  traj.iterations = info.iterations;
  traj.solve_time_s = std::chrono::duration<double>(t1 - t0).count();
  traj.cost = info.cost;
  for (const auto& p : points) traj.points.push_back(from_c_point(p));
  traj.extra["qp_iterations"] = info.qp_iterations;
  traj.extra["max_violation"] = info.max_violation;
  return traj;
}

tg_scp_settings settings_from_args(const RuntimeLibrary& runtime, const ParsedArgs& args) {
  tg_scp_settings settings = runtime.default_settings();
  settings.cost_passes = static_cast<int>(whole_number(args, "--cost-passes", settings.cost_passes, 0, 8));
  settings.max_iterations =
      static_cast<int>(whole_number(args, "--max-iterations", settings.max_iterations, 1, 1000));
  // 0 ... TG_QP_BUDGET_MAX of runtime/tg_scp.c (1000 QPs of at most 100 iterations)
  settings.qp_iteration_budget =
      static_cast<int>(whole_number(args, "--qp-budget", settings.qp_iteration_budget, 0, 100000));
  return settings;
}

}  // namespace trajgen
