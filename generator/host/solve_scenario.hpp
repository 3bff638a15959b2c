// One solve through the loaded runtime: Scenario in, Trajectory out.
#pragma once
#include "host/qp_dump.hpp"
#include "host/runtime_library.hpp"
#include "spec/scenario.hpp"
#include "spec/trajectory.hpp"

namespace trajgen {

// dumper may be null. solve_time_s is the wall time of the runtime's solve
// alone. Without settings, the spec's defaults.
Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          QpDumper* dumper);
Trajectory solve_scenario(const RuntimeLibrary& runtime, const Scenario& scenario,
                          const tg_scp_settings& settings, QpDumper* dumper);

}  // namespace trajgen
