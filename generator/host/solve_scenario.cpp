#include "host/solve_scenario.hpp"

#include <chrono>
#include <vector>

#include "host/runtime_abi.hpp"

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
  // The runtime's own flown-path check of a feasible answer (reported, not
  // part of the status: docs/scp_subproblem.md, "The flown path").
  traj.extra["flown"] = flown_status_word(info.flown_status);
  traj.extra["flown_min_h"] = info.flown_min_h;
  traj.extra["flown_repairs"] = info.flown_repairs;
  return traj;
}

}  // namespace trajgen
